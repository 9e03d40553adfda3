#include "trainer/learning/ppo_diagnostics.h"

#include <cmath>

namespace vpf::trainer {
namespace {
constexpr double kBestBand_m = 0.01;  // paper Eq. 9: the +10 band
}  // namespace

double pearson_correlation(const std::vector<double>& a, const std::vector<double>& b) {
  const size_t n = std::min(a.size(), b.size());
  if (n < 2) return 0;
  double mean_a = 0, mean_b = 0;
  for (size_t i = 0; i < n; ++i) {
    mean_a += a[i];
    mean_b += b[i];
  }
  mean_a /= n;
  mean_b /= n;
  double cov = 0, var_a = 0, var_b = 0;
  for (size_t i = 0; i < n; ++i) {
    cov += (a[i] - mean_a) * (b[i] - mean_b);
    var_a += (a[i] - mean_a) * (a[i] - mean_a);
    var_b += (b[i] - mean_b) * (b[i] - mean_b);
  }
  if (var_a <= 0 || var_b <= 0) return 0;
  return cov / std::sqrt(var_a * var_b);
}

BufferDiagnostics buffer_diagnostics(const RolloutBuffer& buffer, const std::vector<float>& advantages,
                                     const std::array<double, kActionDims>& noise_sd, double reward_scale) {
  BufferDiagnostics d;
  const int64_t n = buffer.size();
  if (n == 0) return d;
  std::vector<double> adv(n);
  int64_t off_best = 0;
  double mean = 0;
  for (int64_t i = 0; i < n; ++i) {
    adv[i] = advantages[i] / reward_scale;
    mean += adv[i];
    off_best += buffer.distances_m()[i] >= kBestBand_m;
  }
  mean /= n;
  double var = 0;
  for (double a : adv) var += (a - mean) * (a - mean);
  d.off_best_share = static_cast<double>(off_best) / n;
  d.advantage_sd = std::sqrt(var / n);
  for (int k = 0; k < kActionDims; ++k) {
    std::vector<double> z(n);
    for (int64_t i = 0; i < n; ++i)
      z[i] = (buffer.actions()[i * kActionDims + k] - buffer.means()[i * kActionDims + k]) / noise_sd[k];
    d.advantage_noise_corr[k] = pearson_correlation(adv, z);
  }
  return d;
}

}  // namespace vpf::trainer
