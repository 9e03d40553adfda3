#include "monitor/topic_stats.h"

namespace vpf::monitor {

void TopicStats::on_sample(const SampleIdentity& id, const StepInfo& info) {
  if (count_ == 0) first_reception_ns_ = id.reception_stamp_ns;
  last_reception_ns_ = id.reception_stamp_ns;
  ++count_;
  ++interval_count_;

  auto [it, first_from_writer] = last_sequence_.try_emplace(id.writer_guid, id.sequence_number);
  if (!first_from_writer) {
    const uint64_t expected = it->second + 1;
    if (id.sequence_number > expected) lost_ += id.sequence_number - expected;
    if (id.sequence_number < expected) ++out_of_order_;
    if (id.sequence_number > it->second) it->second = id.sequence_number;
  }

  if (info.env_id) last_.env_id = info.env_id;
  if (info.episode) last_.episode = info.episode;
  if (info.step) last_.step = info.step;
  if (info.distance_m) last_.distance_m = info.distance_m;
  if (info.reward) {
    last_.reward = info.reward;
    reward_sum_ += *info.reward;
    ++reward_count_;
  }
}

double TopicStats::mean_rate_hz() const {
  if (count_ < 2 || last_reception_ns_ <= first_reception_ns_) return 0.0;
  return static_cast<double>(count_ - 1) * 1e9 / static_cast<double>(last_reception_ns_ - first_reception_ns_);
}

double TopicStats::take_interval_rate_hz(int64_t now_ns) {
  double rate = 0.0;
  if (interval_start_ns_ != 0 && now_ns > interval_start_ns_)
    rate = static_cast<double>(interval_count_) * 1e9 / static_cast<double>(now_ns - interval_start_ns_);
  interval_start_ns_ = now_ns;
  interval_count_ = 0;
  return rate;
}

}  // namespace vpf::monitor
