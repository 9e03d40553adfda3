#include "monitor/monitor.h"

#include "pipeline/reader.h"

namespace vpf::monitor {
namespace {

// What each message type says about its episode and step.
StepInfo step_info(const msg::Observation& m) { return {m.key().env_id(), m.key().episode(), m.key().step(), {}, {}}; }
StepInfo step_info(const msg::Action& m) { return {m.key().env_id(), m.key().episode(), m.key().step(), {}, {}}; }
StepInfo step_info(const msg::StepResult& m) {
  return {m.key().env_id(), m.key().episode(), m.key().step(), m.reward(), m.distance_m()};
}
StepInfo step_info(const msg::RobotState& m) { return {m.key().env_id(), m.key().episode(), m.key().step(), {}, {}}; }
StepInfo step_info(const msg::Episode& m) { return {m.env_id(), m.episode(), m.steps(), {}, {}}; }
StepInfo step_info(const msg::EnvCommand& m) { return {m.env_id(), {}, {}, {}, {}}; }
StepInfo step_info(const msg::TrainerStatus& m) { return {{}, {}, m.epoch(), {}, {}}; }
StepInfo step_info(const msg::RecorderControl&) { return {}; }
StepInfo step_info(const msg::RecorderStatus&) { return {}; }

}  // namespace

Monitor::Monitor(Participant& participant, bool reliable_streams) {
  const std::string_view stream = reliable_streams ? reader_profile(TrafficClass::stream) : kMonitorReaderProfile;
  watch<msg::Observation>(participant, stream);
  watch<msg::Action>(participant, stream);
  watch<msg::StepResult>(participant, stream);
  watch<msg::RobotState>(participant, stream);
  watch<msg::Episode>(participant, reader_profile(TrafficClass::event));
  watch<msg::EnvCommand>(participant, reader_profile(TrafficClass::command));
  watch<msg::TrainerStatus>(participant, reader_profile(TrafficClass::event));
  watch<msg::RecorderControl>(participant, reader_profile(TrafficClass::command));
  watch<msg::RecorderStatus>(participant, reader_profile(TrafficClass::event));
}

Monitor::~Monitor() { stop(); }

void Monitor::stop() {
  stopping_ = true;
  for (auto& thread : threads_)
    if (thread.joinable()) thread.join();
}

template <class T>
void Monitor::watch(Participant& participant, std::string_view profile) {
  auto slot = std::make_unique<Slot>();
  slot->name = std::string(TopicTraits<T>::name);
  Slot* raw_slot = slot.get();
  slots_.push_back(std::move(slot));
  // The reader is created here (not in the thread) so construction errors reach the caller.
  auto reader = std::make_shared<Reader<T>>(participant, profile);
  threads_.emplace_back([this, raw_slot, reader] {
    while (!stopping_) {
      reader->take_each(
          [&](const Sample<T>& sample) {
            {
              std::lock_guard lock(raw_slot->mutex);
              raw_slot->stats.on_sample(sample.id, step_info(sample.data));
            }
            if constexpr (std::is_same_v<T, msg::Episode>) {
              std::lock_guard lock(episodes_mutex_);
              if (sample.data.event() == msg::EPISODE_BEGIN) {
                ++episodes_.begun;
              } else {
                ++episodes_.ended;
                episodes_.last_end = sample.data;
              }
            }
          },
          std::chrono::milliseconds(100));
    }
  });
}

std::vector<Monitor::TopicView> Monitor::snapshot(int64_t now_ns) {
  std::vector<TopicView> views;
  for (auto& slot : slots_) {
    std::lock_guard lock(slot->mutex);
    TopicView view{slot->name, slot->stats, slot->stats.take_interval_rate_hz(now_ns)};
    views.push_back(std::move(view));
  }
  return views;
}

EpisodeSummary Monitor::episodes() {
  std::lock_guard lock(episodes_mutex_);
  return episodes_;
}

}  // namespace vpf::monitor
