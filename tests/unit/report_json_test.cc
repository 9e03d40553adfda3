// The JSON reader / writer and the eval file: round trip, exact format, and one clear
// error naming file and position for anything malformed.
#include <cmath>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "trainer/report/eval_json.h"
#include "trainer/report/json_parser.h"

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
  const JsonValue v = parse_json(R"( {"a": [1, -2.5e3, 0.125], "b": true, "c": null, "d": "x\"\u00e9\n"} )", "t");
  ASSERT_TRUE(v.is_object());
  EXPECT_DOUBLE_EQ(v.find("a")->as_array()[1].as_number(), -2500);
  EXPECT_TRUE(v.find("b")->as_bool());
  EXPECT_TRUE(v.find("c")->is_null());
  EXPECT_EQ(v.find("d")->as_string(), "x\"\xC3\xA9\n");
  EXPECT_EQ(v.find("missing"), nullptr);
}

TEST(JsonParser, RoundTripsDoublesExactly) {
  JsonValue v;
  v.set("third", 1.0 / 3);
  v.set("tiny", 4.9e-324);
  v.set("tenth", 0.1);
  v.set("nan", std::nan(""));
  const std::string text = v.dump(-1);
  EXPECT_EQ(text, R"({"third":0.3333333333333333,"tiny":5e-324,"tenth":0.1,"nan":null})");
  const JsonValue back = parse_json(text, "t");
  EXPECT_EQ(back.find("third")->as_number(), 1.0 / 3);
  EXPECT_EQ(back.find("tiny")->as_number(), 4.9e-324);
}

TEST(JsonParser, MalformedTextNamesFileLineAndColumn) {
  EXPECT_EQ(error_of("{\"a\": 1,\n \"b\": }"), "f.json:2:7: unexpected character '}', expected a value");
  EXPECT_EQ(error_of("{\"a\": 1,}"), "f.json:1:9: expected a string key in object");  // trailing comma
  EXPECT_EQ(error_of("[1 2]"), "f.json:1:4: expected ']' or ',' in array");
  EXPECT_EQ(error_of("{\"a\": 1} x"), "f.json:1:10: unexpected text after the JSON value");
  EXPECT_EQ(error_of(""), "f.json:1:1: unexpected end of file, expected a value");
  EXPECT_NE(error_of("{\"a\": 01}").find("f.json:1:8:"), std::string::npos);  // leading zero
  EXPECT_NE(error_of("{\"a\": NaN}").find("f.json:1:7:"), std::string::npos);
  EXPECT_NE(error_of("{\"a\": 1, \"a\": 2}").find("duplicate key \"a\""), std::string::npos);
  EXPECT_NE(error_of("\"abc").find("unterminated string"), std::string::npos);
  EXPECT_NE(error_of("[1.]").find("expected a digit after '.'"), std::string::npos);
  EXPECT_NE(error_of("tru").find("invalid literal"), std::string::npos);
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
  const JsonValue doc = to_json(sample_result());
  const std::string text = doc.dump(-1);
  EXPECT_NE(text.find(R"("runs":[{"direction":"+x","mean_error_mm":30.5,"duration_s":31.7,"completed":true,"energy_j":812.25)"),
            std::string::npos)
      << text;
  const JsonValue& summary = *doc.find("summary");
  // error over all 3 runs; duration and energy over the 2 completed runs.
  EXPECT_DOUBLE_EQ(summary.find("error_mm")->find("mean")->as_number(), (30.5 + 31.0 + 60.0) / 3);
  EXPECT_DOUBLE_EQ(summary.find("error_mm")->find("max")->as_number(), 60.0);
  EXPECT_DOUBLE_EQ(summary.find("duration_s")->find("median")->as_number(), 31.65);
  EXPECT_DOUBLE_EQ(summary.find("duration_s")->find("n")->as_number(), 2);
  EXPECT_DOUBLE_EQ(summary.find("energy_j")->find("min")->as_number(), 800.0);
  EXPECT_NEAR(summary.find("completion_rate")->as_number(), 2.0 / 3, 1e-15);
  for (const char* key : {"mean", "sd", "min", "max", "median", "iqr"})
    EXPECT_NE(summary.find("error_mm")->find(key), nullptr) << key;
  EXPECT_EQ(doc.find("policy")->as_string(), "checkpoints/hybrid_epoch500.pt");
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
  EXPECT_EQ(to_json(sample_result()).find("inference"), nullptr);
  EXPECT_EQ(to_json(sample_result()).find("env_step"), nullptr);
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
  EXPECT_EQ(error_for(R"({"runs": [{"direction": "up", "mean_error_mm": 1, "duration_s": 1, "completed": true, "energy_j": 2}]})"),
            file + ": runs[0]: \"direction\" must be \"+x\" or \"-x\"");
  EXPECT_EQ(error_for(R"({"runs": [{"direction": "+x", "mean_error_mm": "1", "duration_s": 1, "completed": true, "energy_j": 2}]})"),
            file + ": runs[0]: \"mean_error_mm\": expected a number, found string");
  EXPECT_EQ(error_for(R"({"summary": {}})"), file + ": missing \"runs\"");
  EXPECT_EQ(error_for(R"({"runs": [], "summary": {"error_mm": 3, "duration_s": {}}})"),
            file + ": summary.error_mm: expected an object, found number");
  EXPECT_EQ(error_for("{\"runs\": [\n  {\"direction\": \"+x\",, }]}"),
            file + ":2:22: expected a string key in object");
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
