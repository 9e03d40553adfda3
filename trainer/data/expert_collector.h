#pragma once
// Collects a supervised data set from DDS: subscribes vpf/observation, vpf/action
// (source EXPERT only) and vpf/episode, and pairs observation and action by StepKey.
// The sender is a live `vpf sim --mode expert` or `vpf replay` of a recording; this
// class never reads either's memory or files.
//
// Readers exist from construction, so a sim waiting for subscribers starts publishing
// once the collector is built. collect() returns when the wanted number of expert
// episodes has ended with every step paired, when max_samples pairs are in, when
// nothing arrived for idle_timeout_s, or on SIGINT. No data at all within
// wait_timeout_s is an InputError; so are expert actions in two different frames, and
// data from envs whose vpf/env_info conventions differ.

#include <cstdint>
#include <map>
#include <memory>

#include "pipeline/participant.h"
#include "trainer/data/expert_samples.h"

namespace vpf::trainer {

struct CollectOptions {
  uint32_t episodes = 1;       // expert episodes to collect (0: until idle or max_samples)
  uint64_t max_samples = 0;    // stop at this many pairs (0: no limit)
  double idle_timeout_s = 5;   // stop when nothing arrives this long, once data flowed
  double wait_timeout_s = 60;  // how long to wait for the first sample
  bool quiet = false;          // no progress lines
};

struct CollectStats {
  uint64_t observations = 0, actions = 0, non_expert_actions = 0, unpaired = 0;
  uint32_t episodes_ended = 0, episodes_complete = 0;
  double wall_s = 0;
  std::string stop_reason;
};

class ExpertCollector {
 public:
  ExpertCollector(Participant& participant, const CollectOptions& options);
  ~ExpertCollector();
  ExpertCollector(const ExpertCollector&) = delete;
  ExpertCollector& operator=(const ExpertCollector&) = delete;

  ExpertSamples collect();
  const CollectStats& stats() const { return stats_; }

 private:
  struct Readers;
  void pair_ready(ExpertSamples& out);
  uint32_t complete_episodes() const;
  // The conventions of the envs whose samples were collected (their vpf/env_info); InputError
  // when two of them differ.
  std::string data_conventions(const ExpertSamples& samples) const;

  CollectOptions options_;
  std::unique_ptr<Readers> readers_;
  CollectStats stats_;
  std::map<StepId, std::vector<uint8_t>> pending_pixels_;
  std::map<StepId, std::array<double, 2>> pending_actions_;
  std::map<std::pair<uint32_t, uint32_t>, uint32_t> ended_steps_;   // (env, episode) -> steps
  std::map<std::pair<uint32_t, uint32_t>, uint32_t> paired_steps_;  // (env, episode) -> pairs
  std::map<uint32_t, std::string> env_conventions_;                 // env id -> conventions text
};

}  // namespace vpf::trainer
