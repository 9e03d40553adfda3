// The JSON reader / writer and the eval file: round trip, exact format, and one clear
// error naming file and position for anything malformed.
#include <cmath>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "pipeline/json.h"
#include "trainer/report/eval_json.h"

namespace vpf::report {
namespace {

std::string error_of(const std::string& text) {
  try {
    parse_json(text, "f.json");
  } catch (const JsonError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(JsonParser, ParsesEveryKind) {
  const Json v = parse_json(R"( {"a": [1, -2.5e3, 0.125], "b": true, "c": null, "d": "x\"\u00e9\n"} )", "t");
  ASSERT_TRUE(v.is_object());
  EXPECT_DOUBLE_EQ(v["a"][1].get<double>(), -2500);
  EXPECT_TRUE(v["b"].get<bool>());
  EXPECT_TRUE(v["c"].is_null());
  EXPECT_EQ(v["d"].get<std::string>(), "x\"\xC3\xA9\n");
  EXPECT_EQ(v.find("missing"), v.end());
}

TEST(JsonParser, RoundTripsDoublesExactlyAndWritesNonFiniteAsNullNamingTheField) {
  Json v{{"third", 1.0 / 3}, {"tiny", 4.9e-324}, {"tenth", 0.1}, {"runs", {{{"mean_mm", std::nan("")}}}}};
  ::testing::internal::CaptureStderr();
  const std::string text = dump_json(v, -1, "out.json");
  const std::string warning = ::testing::internal::GetCapturedStderr();
  EXPECT_EQ(text, R"({"third":0.3333333333333333,"tiny":5e-324,"tenth":0.1,"runs":[{"mean_mm":null}]})");
  EXPECT_NE(warning.find("out.json: runs[0].mean_mm is NaN, written as null"), std::string::npos) << warning;
  const Json back = parse_json(text, "t");
  EXPECT_EQ(back["third"].get<double>(), 1.0 / 3);
  EXPECT_EQ(back["tiny"].get<double>(), 4.9e-324);
  EXPECT_TRUE(back["runs"][0]["mean_mm"].is_null());
}

TEST(JsonParser, StringsAreEscaped) {
  const Json v{{"path", "a \"quoted\" \\ path\n"}};
  const std::string text = dump_json(v, -1, "t");
  EXPECT_EQ(text, R"({"path":"a \"quoted\" \\ path\n"})");
  EXPECT_EQ(parse_json(text, "t")["path"], v["path"]);
}

TEST(JsonParser, MalformedTextNamesFileLineAndColumn) {
  EXPECT_EQ(error_of("{\"a\": 1,\n \"b\": }").rfind("f.json:2:7: ", 0), 0u) << error_of("{\"a\": 1,\n \"b\": }");
  EXPECT_EQ(error_of("{\"a\": 1,}").rfind("f.json:1:9: ", 0), 0u) << error_of("{\"a\": 1,}");  // trailing comma
  EXPECT_EQ(error_of("[1 2]").rfind("f.json:1:4: ", 0), 0u) << error_of("[1 2]");
  EXPECT_EQ(error_of("{\"a\": 1} x").rfind("f.json:1:10: ", 0), 0u) << error_of("{\"a\": 1} x");
  EXPECT_NE(error_of("").find("f.json:1:1: "), std::string::npos) << error_of("");
  EXPECT_NE(error_of("{\"a\": 01}").find("f.json:1:"), std::string::npos);  // leading zero
  EXPECT_NE(error_of("{\"a\": NaN}").find("f.json:1:7: "), std::string::npos) << error_of("{\"a\": NaN}");
  EXPECT_NE(error_of("{\"a\": 1, \"a\": 2}").find("duplicate key \"a\""), std::string::npos);
  EXPECT_EQ(error_of("{\"x\": {\"a\": 1}, \"y\": {\"a\": 2}}"), "(no error)") << "one key in two objects is fine";
  EXPECT_NE(error_of("// comment\n{}"), "(no error)");
  EXPECT_NE(error_of("\"abc"), "(no error)");
  EXPECT_NE(error_of("tru").find("f.json:1:"), std::string::npos);
}

EvalResult sample_result() {
  EvalResult r;
  r.policy = "checkpoints/hybrid_epoch500.pt";
  r.path = "test";
  r.runs = {{"+x", 30.5, 31.7, true, 812.25, 1, 990, "path_complete"},
            {"-x", 31.0, 31.6, true, 800.0, 2, 988, "path_complete"},
            {"+x", 60.0, 4.2, false, 90.0, 3, 131, "off_track"}};
  return r;
}

TEST(EvalJson, WritesTheDocumentedFormat) {
  const Json doc = to_json(sample_result());
  const std::string text = doc.dump();
  EXPECT_NE(
      text.find(
          R"("runs":[{"direction":"+x","mean_error_mm":30.5,"duration_s":31.7,"completed":true,"energy_j":812.25)"),
      std::string::npos)
      << text;
  const Json& summary = doc["summary"];
  // error over all 3 runs; duration and energy over the 2 completed runs.
  EXPECT_DOUBLE_EQ(summary["error_mm"]["mean"].get<double>(), (30.5 + 31.0 + 60.0) / 3);
  EXPECT_DOUBLE_EQ(summary["error_mm"]["max"].get<double>(), 60.0);
  EXPECT_DOUBLE_EQ(summary["duration_s"]["median"].get<double>(), 31.65);
  EXPECT_DOUBLE_EQ(summary["duration_s"]["n"].get<double>(), 2);
  EXPECT_DOUBLE_EQ(summary["energy_j"]["min"].get<double>(), 800.0);
  EXPECT_NEAR(summary["completion_rate"].get<double>(), 2.0 / 3, 1e-15);
  for (const char* key : {"mean", "sd", "min", "max", "median", "iqr"})
    EXPECT_TRUE(summary["error_mm"].contains(key)) << key;
  EXPECT_EQ(doc["policy"].get<std::string>(), "checkpoints/hybrid_epoch500.pt");
}

TEST(EvalJson, FileRoundTrip) {
  const std::string file = ::testing::TempDir() + "/vpf_eval_roundtrip.json";
  write_eval_json(sample_result(), file);
  const EvalResult back = read_eval_json(file);
  ASSERT_EQ(back.runs.size(), 3u);
  EXPECT_EQ(back.policy, "checkpoints/hybrid_epoch500.pt");
  EXPECT_EQ(back.path, "test");
  EXPECT_EQ(back.runs[1].direction, "-x");
  EXPECT_DOUBLE_EQ(back.runs[0].duration_s, 31.7);
  EXPECT_FALSE(back.runs[2].completed);
  EXPECT_EQ(back.runs[2].steps, 131u);
  EXPECT_EQ(back.runs[2].end_reason, "off_track");
  EXPECT_EQ(to_json(back).dump(), to_json(sample_result()).dump());
}

TEST(EvalJson, WhereItRanAndTheLatenciesRoundTrip) {
  EvalResult r = sample_result();
  r.env = "env 3 on DDS domain 7";
  // 1..100 ms: R type 7 gives p50 = 50.5 and p99 = 99.01 by hand (1 + 0.99 * 99).
  std::vector<double> times_ms;
  for (int i = 100; i >= 1; --i) times_ms.push_back(i);
  r.inference = latency_of(times_ms);
  EXPECT_DOUBLE_EQ(r.inference.p50_ms, 50.5);
  EXPECT_NEAR(r.inference.p99_ms, 99.01, 1e-12);
  EXPECT_DOUBLE_EQ(r.inference.max_ms, 100);
  EXPECT_EQ(r.inference.n, 100u);
  r.env_step = latency_of({0.9, 0.8, 1.3});
  const std::string file = ::testing::TempDir() + "/vpf_eval_latency.json";
  write_eval_json(r, file);
  const EvalResult back = read_eval_json(file);
  EXPECT_EQ(back.env, r.env);
  EXPECT_DOUBLE_EQ(back.inference.p99_ms, r.inference.p99_ms);
  EXPECT_EQ(back.inference.n, 100u);
  EXPECT_DOUBLE_EQ(back.env_step.p50_ms, 0.9);
  EXPECT_DOUBLE_EQ(back.env_step.max_ms, 1.3);
  EXPECT_EQ(back.env_step.n, 3u);
  EXPECT_EQ(latency_of({}).n, 0u) << "nothing measured: no latency in the file";
  EXPECT_FALSE(to_json(sample_result()).contains("inference"));
  EXPECT_FALSE(to_json(sample_result()).contains("env_step"));
}

TEST(EvalJson, ShapeErrorsNameFileAndPlace) {
  const std::string file = ::testing::TempDir() + "/vpf_eval_bad.json";
  auto error_for = [&](const std::string& text) {
    std::ofstream(file) << text;
    try {
      read_eval_json(file);
    } catch (const JsonError& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  EXPECT_EQ(error_for(R"({"runs": [{"direction": "+x", "duration_s": 1, "completed": true, "energy_j": 2}]})"),
            file + ": runs[0]: missing \"mean_error_mm\"");
  EXPECT_EQ(
      error_for(
          R"({"runs": [{"direction": "up", "mean_error_mm": 1, "duration_s": 1, "completed": true, "energy_j": 2}]})"),
      file + ": runs[0]: \"direction\" must be \"+x\" or \"-x\"");
  EXPECT_EQ(
      error_for(
          R"({"runs": [{"direction": "+x", "mean_error_mm": "1", "duration_s": 1, "completed": true, "energy_j": 2}]})"),
      file + ": runs[0]: \"mean_error_mm\": expected a number, found string");
  EXPECT_EQ(error_for(R"({"summary": {}})"), file + ": missing \"runs\"");
  EXPECT_EQ(error_for(R"({"runs": [], "summary": {"error_mm": 3, "duration_s": {}}})"),
            file + ": summary.error_mm: expected an object, found number");
  EXPECT_EQ(error_for("{\"runs\": [\n  {\"direction\": \"+x\",, }]}").rfind(file + ":2:22: ", 0), 0u)
      << error_for("{\"runs\": [\n  {\"direction\": \"+x\",, }]}");
  EXPECT_EQ(error_for("[]"), file + ": expected an object, found array");
  try {
    read_eval_json("/nonexistent/eval.json");
    FAIL();
  } catch (const JsonError& e) {
    EXPECT_EQ(std::string(e.what()), "/nonexistent/eval.json: cannot open file");
  }
}

}  // namespace
}  // namespace vpf::report
