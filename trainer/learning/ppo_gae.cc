#include "trainer/learning/ppo_gae.h"

#include <cmath>
#include <limits>

namespace vpf::trainer {

GaeResult compute_gae(const std::vector<float>& rewards, const std::vector<float>& values,
                      const std::vector<StepEnd>& ends, const std::vector<int64_t>& next,
                      const std::vector<float>& bootstrap, int64_t size, double gamma, double lambda) {
  GaeResult out;
  out.advantages.assign(size, 0.0f);
  out.returns.assign(size, 0.0f);
  // Backwards: every step's successor (a larger index) is done before the step itself.
  for (int64_t t = size - 1; t >= 0; --t) {
    const bool continues = ends[t] == StepEnd::none && next[t] >= 0;
    double v_next = 0;  // terminal
    if (continues)
      v_next = values[next[t]];
    else if (ends[t] != StepEnd::terminal)
      v_next = bootstrap[t];  // cut by the buffer, or truncated
    const double delta = rewards[t] + gamma * v_next - values[t];
    const double a = delta + (continues ? gamma * lambda * out.advantages[next[t]] : 0.0);
    out.advantages[t] = static_cast<float>(a);
    out.returns[t] = static_cast<float>(a + values[t]);
  }
  return out;
}

double explained_variance(const std::vector<float>& values, const std::vector<float>& returns, int64_t n) {
  if (n < 2) return std::numeric_limits<double>::quiet_NaN();
  double mean_r = 0, mean_d = 0;
  for (int64_t i = 0; i < n; ++i) {
    mean_r += returns[i];
    mean_d += returns[i] - values[i];
  }
  mean_r /= n;
  mean_d /= n;
  double var_r = 0, var_d = 0;
  for (int64_t i = 0; i < n; ++i) {
    var_r += (returns[i] - mean_r) * (returns[i] - mean_r);
    const double d = returns[i] - values[i] - mean_d;
    var_d += d * d;
  }
  if (var_r == 0) return std::numeric_limits<double>::quiet_NaN();
  return 1.0 - var_d / var_r;
}

}  // namespace vpf::trainer
