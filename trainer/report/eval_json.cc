#include "trainer/report/eval_json.h"

#include <cmath>
#include <fstream>
#include <limits>

namespace vpf::report {
namespace {

Json summary_json(const Summary& s) {
  return Json{{"n", s.n},     {"mean", s.mean},     {"sd", s.sd},  {"min", s.min},
              {"max", s.max}, {"median", s.median}, {"iqr", s.iqr}};
}

// Reads fields of one object, every error naming the file and the object's place.
class FieldReader {
 public:
  FieldReader(const Json& object, std::string where) : object_(object), where_(std::move(where)) {
    if (!object.is_object()) fail(std::string("expected an object, found ") + type_of(object));
  }

  [[noreturn]] void fail(const std::string& what) const { throw JsonError(where_ + ": " + what); }

  const Json* optional(const std::string& key) const {
    const auto it = object_.find(key);
    return it == object_.end() ? nullptr : &*it;
  }
  const Json& required(const std::string& key) const {
    const Json* v = optional(key);
    if (!v) fail("missing \"" + key + "\"");
    return *v;
  }
  double number(const std::string& key) const { return number_of(required(key), key); }
  bool boolean(const std::string& key) const {
    const Json& v = required(key);
    if (!v.is_boolean()) fail("\"" + key + "\": expected a boolean, found " + type_of(v));
    return v.get<bool>();
  }
  std::string string_or(const std::string& key, const std::string& fallback) const {
    const Json* v = optional(key);
    if (!v) return fallback;
    if (!v->is_string()) fail("\"" + key + "\": expected a string, found " + type_of(*v));
    return v->get<std::string>();
  }
  double number_or(const std::string& key, double fallback) const {
    const Json* v = optional(key);
    return v ? number_of(*v, key) : fallback;
  }
  const std::string& where() const { return where_; }

  static std::string type_of(const Json& v) { return v.type_name(); }

 private:
  double number_of(const Json& v, const std::string& key) const {
    if (!v.is_number()) fail("\"" + key + "\": expected a number, found " + type_of(v));
    return v.get<double>();
  }
  const Json& object_;
  std::string where_;
};

EvalRun run_from_json(const Json& value, const std::string& where) {
  const FieldReader f(value, where);
  EvalRun run;
  run.direction = f.string_or("direction", "");
  if (run.direction != "+x" && run.direction != "-x") f.fail("\"direction\" must be \"+x\" or \"-x\"");
  run.mean_error_mm = f.number("mean_error_mm");
  run.duration_s = f.number("duration_s");
  run.completed = f.boolean("completed");
  run.energy_j = f.number("energy_j");
  if (run.mean_error_mm < 0 || run.duration_s < 0 || run.energy_j < 0)
    f.fail("mean_error_mm, duration_s and energy_j must not be negative");
  const double seed = f.number_or("seed", 0), steps = f.number_or("steps", 0);
  if (seed < 0 || seed != std::floor(seed) || steps < 0 || steps != std::floor(steps) || steps > 4294967295.0)
    f.fail("\"seed\" and \"steps\" must be non-negative integers");
  run.seed = static_cast<uint64_t>(seed);
  run.steps = static_cast<uint32_t>(steps);
  run.end_reason = f.string_or("end_reason", "");
  return run;
}

Json latency_json(const EvalResult::Latency& l) {
  return Json{{"p50_ms", l.p50_ms}, {"p99_ms", l.p99_ms}, {"max_ms", l.max_ms}, {"steps", l.n}};
}

EvalResult::Latency latency_from_json(const Json& value, const std::string& where) {
  const FieldReader f(value, where);
  EvalResult::Latency l;
  l.p50_ms = f.number_or("p50_ms", 0);
  l.p99_ms = f.number_or("p99_ms", 0);
  l.max_ms = f.number_or("max_ms", 0);
  l.n = static_cast<uint64_t>(f.number_or("steps", 0));
  return l;
}

}  // namespace

Json to_json(const EvalResult& result) {
  Json runs = Json::array();
  for (const EvalRun& run : result.runs)
    runs.push_back(Json{{"direction", run.direction},
                        {"mean_error_mm", run.mean_error_mm},
                        {"duration_s", run.duration_s},
                        {"completed", run.completed},
                        {"energy_j", run.energy_j},
                        {"seed", run.seed},
                        {"steps", run.steps},
                        {"end_reason", run.end_reason}});
  const EvalSummary s = summarise(result);
  const Json summary{{"error_mm", summary_json(s.error_mm)},
                     {"duration_s", summary_json(s.duration_s)},
                     {"energy_j", summary_json(s.energy_j)},
                     {"completion_rate", s.completion_rate}};

  Json doc{{"policy", result.policy}, {"path", result.path}, {"workbench", result.workbench}};
  if (!result.realism.empty()) doc["realism"] = result.realism;
  if (!result.policy_realism.empty()) doc["policy_realism"] = result.policy_realism;
  doc["runs"] = std::move(runs);
  doc["summary"] = summary;
  if (!result.env.empty()) doc["env"] = result.env;
  if (result.inference.n > 0) doc["inference"] = latency_json(result.inference);
  if (result.env_step.n > 0) doc["env_step"] = latency_json(result.env_step);
  return doc;
}

EvalResult eval_result_from_json(const Json& document, const std::string& source) {
  const FieldReader top(document, source);
  EvalResult result;
  result.policy = top.string_or("policy", "");
  result.path = top.string_or("path", "");
  result.workbench = top.string_or("workbench", "");
  result.realism = top.string_or("realism", "");
  result.policy_realism = top.string_or("policy_realism", "");
  result.env = top.string_or("env", "");
  if (const Json* latency = top.optional("inference"))
    result.inference = latency_from_json(*latency, source + ": inference");
  if (const Json* latency = top.optional("env_step"))
    result.env_step = latency_from_json(*latency, source + ": env_step");
  const Json& runs = top.required("runs");
  if (!runs.is_array()) top.fail("\"runs\": expected an array, found " + FieldReader::type_of(runs));
  for (std::size_t i = 0; i < runs.size(); ++i)
    result.runs.push_back(run_from_json(runs[i], source + ": runs[" + std::to_string(i) + "]"));
  if (const Json* summary = top.optional("summary")) {
    const FieldReader s(*summary, source + ": summary");
    for (const char* key : {"error_mm", "duration_s"}) FieldReader(s.required(key), s.where() + "." + key);
  }
  return result;
}

void write_eval_json(const EvalResult& result, const std::string& file) {
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  if (!out) throw JsonError(file + ": cannot open for writing");
  out << dump_json(to_json(result), 2, file) << '\n';
  out.flush();
  if (!out) throw JsonError(file + ": write failed (disk full?)");
}

EvalResult read_eval_json(const std::string& file) { return eval_result_from_json(read_json_file(file), file); }

}  // namespace vpf::report
