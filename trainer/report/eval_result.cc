#include "trainer/report/eval_result.h"

#include <algorithm>
#include <limits>

namespace vpf::report {
namespace {

template <class Field>
std::vector<double> collect(const EvalResult& result, bool completed_only, Field field) {
  std::vector<double> out;
  for (const EvalRun& run : result.runs)
    if (run.completed || !completed_only) out.push_back(field(run));
  return out;
}

}  // namespace

std::vector<double> error_samples_mm(const EvalResult& result) {
  return collect(result, false, [](const EvalRun& r) { return r.mean_error_mm; });
}
std::vector<double> duration_samples_s(const EvalResult& result) {
  return collect(result, true, [](const EvalRun& r) { return r.duration_s; });
}
std::vector<double> energy_samples_j(const EvalResult& result) {
  return collect(result, true, [](const EvalRun& r) { return r.energy_j; });
}

EvalSummary summarise(const EvalResult& result) {
  EvalSummary s;
  s.error_mm = summarise(error_samples_mm(result));
  s.duration_s = summarise(duration_samples_s(result));
  s.energy_j = summarise(energy_samples_j(result));
  std::size_t completed = 0;
  for (const EvalRun& run : result.runs) completed += run.completed ? 1 : 0;
  s.completion_rate = result.runs.empty() ? std::numeric_limits<double>::quiet_NaN()
                                          : static_cast<double>(completed) / static_cast<double>(result.runs.size());
  return s;
}

EvalResult::Latency latency_of(const std::vector<double>& times_ms) {
  EvalResult::Latency l;
  l.n = times_ms.size();
  if (times_ms.empty()) return l;
  l.p50_ms = quantile_type7(times_ms, 0.5);
  l.p99_ms = quantile_type7(times_ms, 0.99);
  for (double t : times_ms) l.max_ms = std::max(l.max_ms, t);
  return l;
}

}  // namespace vpf::report
