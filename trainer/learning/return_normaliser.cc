#include "trainer/learning/return_normaliser.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "pipeline/errors.h"

namespace vpf::trainer {

void ReturnNormaliser::update(const float* targets, int64_t n) {
  if (n <= 0) return;
  double batch_mean = 0;
  for (int64_t i = 0; i < n; ++i) batch_mean += targets[i];
  batch_mean /= static_cast<double>(n);
  double batch_m2 = 0;
  for (int64_t i = 0; i < n; ++i) batch_m2 += (targets[i] - batch_mean) * (targets[i] - batch_mean);
  // Merge (count_, mean_, m2_) with (n, batch_mean, batch_m2).
  const double total = static_cast<double>(count_ + n);
  const double delta = batch_mean - mean_;
  mean_ += delta * static_cast<double>(n) / total;
  m2_ += batch_m2 + delta * delta * static_cast<double>(count_) * static_cast<double>(n) / total;
  count_ += n;
}

double ReturnNormaliser::sd() const {
  if (count_ < 2) return 1.0;
  return std::max(kMinSd, std::sqrt(m2_ / static_cast<double>(count_)));
}

std::string ReturnNormaliser::to_text() const {
  char text[160];
  std::snprintf(text, sizeof text,
                "# ppo_state.return_mean = %.17g\n# ppo_state.return_m2 = %.17g\n"
                "# ppo_state.return_count = %lld\n",
                mean_, m2_, static_cast<long long>(count_));
  return text;
}

void ReturnNormaliser::from_text(const std::string& text, const std::string& where) {
  std::istringstream in(text);
  std::string line;
  for (int line_no = 1; std::getline(in, line); ++line_no) {
    if (line.rfind("# ppo_state.return_", 0) != 0) continue;
    const size_t eq = line.find(" = ");
    const std::string key = eq == std::string::npos ? "" : line.substr(19, eq - 19);
    try {
      const std::string value = line.substr(eq + 3);
      if (key == "mean")
        mean_ = std::stod(value);
      else if (key == "m2")
        m2_ = std::stod(value);
      else if (key == "count")
        count_ = std::stoll(value);
      else
        throw std::invalid_argument(key);
    } catch (const std::exception&) {
      throw InputError(where + ":" + std::to_string(line_no) + ": bad return statistics line '" + line + "'");
    }
  }
  if (!std::isfinite(mean_) || !std::isfinite(m2_) || m2_ < 0 || count_ < 0)
    throw InputError(where + ": return statistics out of range (mean " + std::to_string(mean_) + ", m2 " +
                     std::to_string(m2_) + ", count " + std::to_string(count_) + ")");
}

}  // namespace vpf::trainer
