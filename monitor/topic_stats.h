#pragma once
// Per-topic statistics of what a monitor received: counts, loss and order from
// each writer's sequence numbers, rates, and the latest episode/step seen.
// Pure (no DDS): fed with sample identities, unit-tested on its own.

#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <string>

#include "pipeline/sample_identity.h"

namespace vpf::monitor {

struct StepInfo {  // what a sample says about where the episode is
  std::optional<uint32_t> env_id, episode, step;
  std::optional<double> reward, distance_m;
};

class TopicStats {
 public:
  void on_sample(const SampleIdentity& id, const StepInfo& info);

  uint64_t count() const { return count_; }
  // Sequence numbers skipped by a writer: samples this reader never got.
  uint64_t lost() const { return lost_; }
  // Samples that came again or out of order (should stay 0 under RELIABLE).
  uint64_t out_of_order() const { return out_of_order_; }
  size_t writers() const { return last_sequence_.size(); }
  // Mean rate between the first and the last sample received, Hz.
  double mean_rate_hz() const;
  // Rate since the previous call (for a live view refreshed every second).
  double take_interval_rate_hz(int64_t now_ns);
  const StepInfo& last() const { return last_; }
  double mean_reward() const { return reward_count_ ? reward_sum_ / reward_count_ : 0.0; }
  uint64_t reward_count() const { return reward_count_; }

 private:
  uint64_t count_ = 0, lost_ = 0, out_of_order_ = 0;
  std::map<std::array<uint8_t, 16>, uint64_t> last_sequence_;
  int64_t first_reception_ns_ = 0, last_reception_ns_ = 0;
  uint64_t interval_count_ = 0;
  int64_t interval_start_ns_ = 0;
  StepInfo last_;
  double reward_sum_ = 0.0;
  uint64_t reward_count_ = 0;
};

}  // namespace vpf::monitor
