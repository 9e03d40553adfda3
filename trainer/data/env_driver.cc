#include "trainer/data/env_driver.h"

#include <map>
#include <optional>

#include "pipeline/reader.h"
#include "pipeline/writer.h"

namespace vpf::trainer {

// Actions never wait for a reader (pipeline/profiles/vpf_dds_profiles.xml says why).
constexpr const char* kLockstepWriterProfile = "vpf_lockstep_writer";

struct EnvDriver::Impl {
  Impl(Participant& p, bool read_path_state)
      : commands(p), actions(p, kLockstepWriterProfile), observations(p), results(p), env_infos(p), episodes(p) {
    if (read_path_state) path_states.emplace(p);
    std::vector<ReaderCore*> answer = {&observations.core(), &results.core()};
    if (path_states) answer.push_back(&path_states->core());
    any_answer.emplace(std::move(answer));
  }
  Writer<msg::EnvCommand> commands;
  Writer<msg::Action> actions;
  Reader<msg::Observation> observations;
  Reader<msg::StepResult> results;
  std::optional<Reader<msg::PathState>> path_states;
  std::optional<AnyReaderWait> any_answer;  // of the three above; destroyed before them
  Reader<msg::EnvInfo> env_infos;
  std::map<uint32_t, msg::EnvInfo> newest_info;  // by env id
  Reader<msg::Episode> episodes;
  std::map<uint32_t, msg::Episode> newest_begin;  // by env id
  struct PendingReset {
    std::optional<uint32_t> begin_before;  // the newest BEGIN when it was sent
    ResetSpec spec;
  };
  std::map<uint32_t, PendingReset> last_reset;  // by env id

  void take_episodes() {
    episodes.take_each(
        [&](const Sample<msg::Episode>& s) {
          if (s.data.event() != msg::EPISODE_BEGIN) return;
          const auto it = newest_begin.find(s.data.env_id());
          if (it == newest_begin.end() || s.data.episode() > it->second.episode())
            newest_begin[s.data.env_id()] = s.data;
        },
        std::chrono::nanoseconds(0));
  }
};

EnvDriver::EnvDriver(Participant& participant, std::vector<uint32_t> env_ids, bool read_path_state)
    : env_ids_(std::move(env_ids)),
      domain_id_(participant.options().domain_id),
      impl_(std::make_unique<Impl>(participant, read_path_state)) {}

bool EnvDriver::reads_path_state() const { return impl_->path_states.has_value(); }

EnvDriver::~EnvDriver() = default;

bool EnvDriver::wait_matched(std::chrono::milliseconds timeout) {
  const size_t n = env_ids_.size();
  return impl_->commands.wait_for_readers(n, timeout) && impl_->actions.wait_for_readers(n, timeout) &&
         impl_->observations.wait_for_writers(n, timeout);
}

void EnvDriver::reset(size_t env_index, const ResetSpec& spec) {
  msg::EnvCommand command;
  command.env_id(env_ids_.at(env_index));
  command.kind(msg::COMMAND_RESET);
  command.path(spec.path);
  command.direction(spec.direction < 0 ? -1 : +1);
  command.seed(spec.seed);
  command.mode(spec.mode);
  command.max_steps(spec.max_steps);
  command.policy_conventions(spec.policy_conventions);
  impl_->take_episodes();
  const auto newest = impl_->newest_begin.find(command.env_id());
  impl_->last_reset[command.env_id()] = {
      newest == impl_->newest_begin.end() ? std::nullopt : std::optional<uint32_t>(newest->second.episode()), spec};
  impl_->commands.write(command);
}

bool EnvDriver::reset_begun(size_t env_index) {
  const uint32_t env_id = env_ids_.at(env_index);
  impl_->take_episodes();
  const auto reset = impl_->last_reset.find(env_id);
  const auto begin = impl_->newest_begin.find(env_id);
  if (reset == impl_->last_reset.end() || begin == impl_->newest_begin.end()) return false;
  const msg::Episode& b = begin->second;
  const ResetSpec& spec = reset->second.spec;
  const bool newer = !reset->second.begin_before || b.episode() > *reset->second.begin_before;
  return newer && b.seed() == spec.seed && b.direction() == (spec.direction < 0 ? -1 : +1) && b.mode() == spec.mode;
}

std::optional<msg::EnvInfo> EnvDriver::env_info(size_t env_index, std::chrono::milliseconds timeout) {
  const uint32_t env_id = env_ids_.at(env_index);
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  do {
    impl_->env_infos.take_each([&](const Sample<msg::EnvInfo>& s) { impl_->newest_info[s.data.env_id()] = s.data; },
                               std::chrono::milliseconds(20));
    // Keep taking until the deadline only while this env's has not come.
    if (impl_->newest_info.count(env_id)) break;
  } while (std::chrono::steady_clock::now() < deadline);
  const auto it = impl_->newest_info.find(env_id);
  if (it == impl_->newest_info.end()) return std::nullopt;
  return it->second;
}

void EnvDriver::forget(size_t env_index) {
  impl_->take_episodes();
  const uint32_t env_id = env_ids_.at(env_index);
  impl_->newest_begin.erase(env_id);
  impl_->last_reset.erase(env_id);
}

void EnvDriver::send(const msg::Action& action) { impl_->actions.write(action); }

void EnvDriver::close_all() {
  for (uint32_t id : env_ids_) {
    msg::EnvCommand command;
    command.env_id(id);
    command.kind(msg::COMMAND_CLOSE);
    impl_->commands.write(command);
  }
  impl_->commands.wait_acknowledged(std::chrono::seconds(5));
}

int EnvDriver::index_of(uint32_t env_id) const {
  for (size_t i = 0; i < env_ids_.size(); ++i)
    if (env_ids_[i] == env_id) return static_cast<int>(i);
  return -1;
}

size_t EnvDriver::poll(const std::function<void(size_t, const msg::Observation&)>& on_observation,
                       const std::function<void(size_t, const msg::StepResult&)>& on_result,
                       std::chrono::nanoseconds timeout,
                       const std::function<void(size_t, const msg::PathState&)>& on_path_state) {
  const auto deliver = [&](auto& reader, const auto& on_sample) {
    return reader.take_each(
        [&](const auto& s) {
          const int i = index_of(s.data.key().env_id());
          if (i < 0)
            ++foreign_;
          else
            on_sample(static_cast<size_t>(i), s.data);
        },
        std::chrono::nanoseconds(0));
  };
  const auto take_path_states = [&] {
    if (!impl_->path_states) return size_t{0};
    return deliver(*impl_->path_states, [&](size_t i, const msg::PathState& p) {
      if (on_path_state) on_path_state(i, p);
    });
  };
  // Results first: a step's result is published before the next observation, and taking it
  // first lets the collector close the step before it sees the successor. Path states come
  // before the observation they describe.
  const auto take_all = [&] {
    size_t got = deliver(impl_->results, on_result);
    got += take_path_states();
    got += deliver(impl_->observations, on_observation);
    got += take_path_states();  // those that came while the observations were taken
    return got + deliver(impl_->results, on_result);
  };
  size_t got = take_all();
  // Nothing yet: one wait on all three topics (the answer's parts arrive in any order).
  if (got == 0 && impl_->any_answer->wait(timeout)) got = take_all();
  return got;
}

}  // namespace vpf::trainer
