#include "trainer/report/eval_json.h"

#include <cmath>
#include <fstream>
#include <limits>

#include "trainer/report/json_parser.h"

namespace vpf::report {
namespace {

JsonValue summary_json(const Summary& s) {
  JsonValue out;
  out.set("n", s.n);
  out.set("mean", s.mean);
  out.set("sd", s.sd);
  out.set("min", s.min);
  out.set("max", s.max);
  out.set("median", s.median);
  out.set("iqr", s.iqr);
  return out;
}

// Reads fields of one object, every error naming the file and the object's place.
class FieldReader {
 public:
  FieldReader(const JsonValue& object, std::string where) : object_(object), where_(std::move(where)) {
    if (!object.is_object()) fail(std::string("expected an object, found ") + object.type_name());
  }

  [[noreturn]] void fail(const std::string& what) const { throw JsonError(where_ + ": " + what); }

  const JsonValue* optional(const std::string& key) const { return object_.find(key); }
  const JsonValue& required(const std::string& key) const {
    const JsonValue* v = object_.find(key);
    if (!v) fail("missing \"" + key + "\"");
    return *v;
  }
  template <class Get>
  auto typed(const JsonValue& v, const std::string& key, Get get) const {
    try {
      return get(v);
    } catch (const JsonError& e) {
      fail("\"" + key + "\": " + e.what());
    }
  }
  double number(const std::string& key) const {
    const double d = typed(required(key), key, [](const JsonValue& v) { return v.as_number(); });
    return d;
  }
  bool boolean(const std::string& key) const {
    return typed(required(key), key, [](const JsonValue& v) { return v.as_bool(); });
  }
  std::string string_or(const std::string& key, const std::string& fallback) const {
    const JsonValue* v = optional(key);
    return v ? typed(*v, key, [](const JsonValue& x) { return x.as_string(); }) : fallback;
  }
  double number_or(const std::string& key, double fallback) const {
    const JsonValue* v = optional(key);
    return v ? typed(*v, key, [](const JsonValue& x) { return x.as_number(); }) : fallback;
  }
  const std::string& where() const { return where_; }

 private:
  const JsonValue& object_;
  std::string where_;
};

EvalRun run_from_json(const JsonValue& value, const std::string& where) {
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

JsonValue latency_json(const EvalResult::Latency& l) {
  JsonValue v;
  v.set("p50_ms", l.p50_ms);
  v.set("p99_ms", l.p99_ms);
  v.set("max_ms", l.max_ms);
  v.set("steps", static_cast<double>(l.n));
  return v;
}

EvalResult::Latency latency_from_json(const JsonValue& value, const std::string& where) {
  const FieldReader f(value, where);
  EvalResult::Latency l;
  l.p50_ms = f.number_or("p50_ms", 0);
  l.p99_ms = f.number_or("p99_ms", 0);
  l.max_ms = f.number_or("max_ms", 0);
  l.n = static_cast<uint64_t>(f.number_or("steps", 0));
  return l;
}

}  // namespace

JsonValue to_json(const EvalResult& result) {
  JsonValue::Array runs;
  for (const EvalRun& run : result.runs) {
    JsonValue r;
    r.set("direction", run.direction);
    r.set("mean_error_mm", run.mean_error_mm);
    r.set("duration_s", run.duration_s);
    r.set("completed", run.completed);
    r.set("energy_j", run.energy_j);
    r.set("seed", static_cast<double>(run.seed));
    r.set("steps", static_cast<double>(run.steps));
    r.set("end_reason", run.end_reason);
    runs.push_back(std::move(r));
  }
  const EvalSummary s = summarise(result);
  JsonValue summary;
  summary.set("error_mm", summary_json(s.error_mm));
  summary.set("duration_s", summary_json(s.duration_s));
  summary.set("energy_j", summary_json(s.energy_j));
  summary.set("completion_rate", s.completion_rate);

  JsonValue doc;
  doc.set("policy", result.policy);
  doc.set("path", result.path);
  doc.set("workbench", result.workbench);
  if (!result.realism.empty()) doc.set("realism", result.realism);
  if (!result.policy_realism.empty()) doc.set("policy_realism", result.policy_realism);
  doc.set("runs", std::move(runs));
  doc.set("summary", std::move(summary));
  if (!result.env.empty()) doc.set("env", result.env);
  if (result.inference.n > 0) doc.set("inference", latency_json(result.inference));
  if (result.env_step.n > 0) doc.set("env_step", latency_json(result.env_step));
  return doc;
}

EvalResult eval_result_from_json(const JsonValue& document, const std::string& source) {
  const FieldReader top(document, source);
  EvalResult result;
  result.policy = top.string_or("policy", "");
  result.path = top.string_or("path", "");
  result.workbench = top.string_or("workbench", "");
  result.realism = top.string_or("realism", "");
  result.policy_realism = top.string_or("policy_realism", "");
  result.env = top.string_or("env", "");
  if (const JsonValue* latency = top.optional("inference"))
    result.inference = latency_from_json(*latency, source + ": inference");
  if (const JsonValue* latency = top.optional("env_step"))
    result.env_step = latency_from_json(*latency, source + ": env_step");
  const JsonValue& runs = top.required("runs");
  if (!runs.is_array()) top.fail(std::string("\"runs\": expected an array, found ") + runs.type_name());
  for (std::size_t i = 0; i < runs.as_array().size(); ++i)
    result.runs.push_back(run_from_json(runs.as_array()[i], source + ": runs[" + std::to_string(i) + "]"));
  if (const JsonValue* summary = top.optional("summary")) {
    const FieldReader s(*summary, source + ": summary");
    for (const char* key : {"error_mm", "duration_s"}) FieldReader(s.required(key), s.where() + "." + key);
  }
  return result;
}

void write_eval_json(const EvalResult& result, const std::string& file) {
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  if (!out) throw JsonError(file + ": cannot open for writing");
  out << to_json(result).dump(2) << '\n';
  out.flush();
  if (!out) throw JsonError(file + ": write failed (disk full?)");
}

EvalResult read_eval_json(const std::string& file) { return eval_result_from_json(read_json_file(file), file); }

}  // namespace vpf::report
