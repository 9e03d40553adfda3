#pragma once
// Running statistics of the critic's targets, for value normalisation [ours; "ValueNorm"
// of common PPO implementations]: the critic learns (G - mean) / sd instead of the raw
// return G, so its targets stay O(1) whatever the reward scale (Eq. 9 returns reach
// ~1 000 here, out of reach of a fresh critic at any sane learning rate), and V = mean +
// sd * critic(s). Mean and variance are over every target seen so far, merged one batch
// at a time (Chan et al.'s pairwise update: exact, order-free). Before any batch: mean 0,
// sd 1 (the identity). sd never drops below kMinSd, so a buffer of equal returns does not
// blow the targets up. Torch-free; kept in PPO checkpoints as text, so resuming is exact.

#include <cstdint>
#include <string>

namespace vpf::trainer {

class ReturnNormaliser {
 public:
  static constexpr double kMinSd = 1e-3;

  void update(const float* targets, int64_t n);
  double mean() const { return mean_; }
  double sd() const;
  int64_t count() const { return count_; }
  double normalise(double target) const { return (target - mean_) / sd(); }
  double denormalise(double normalised) const { return mean_ + sd() * normalised; }

  // "# ppo_state.KEY = VALUE" lines (the checkpoint's config text; ignored by the SL and
  // PPO config parsers) and back; from_text leaves the identity when the text has none
  // and throws InputError naming `where` for a malformed line.
  std::string to_text() const;
  void from_text(const std::string& text, const std::string& where);

 private:
  double mean_ = 0, m2_ = 0;  // m2: sum of squared deviations from the mean
  int64_t count_ = 0;
};

}  // namespace vpf::trainer
