#pragma once
// Subscribes to every vpf topic, one reader thread each (a slow topic never
// delays another), and keeps TopicStats per topic. Stream topics are read
// best-effort by default so that watching never throttles training.

#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "monitor/topic_stats.h"
#include "pipeline/participant.h"

namespace vpf::monitor {

struct EpisodeSummary {  // the latest vpf/episode end marker
  uint64_t begun = 0, ended = 0;
  std::optional<vpf::msg::Episode> last_end;
};

class Monitor {
 public:
  // reliable_streams: read stream topics with the lossless stream profile instead.
  Monitor(Participant& participant, bool reliable_streams);
  ~Monitor();  // stops and joins the reader threads

  void stop();
  struct TopicView {
    std::string name;
    TopicStats stats;
    double interval_rate_hz = 0.0;
  };
  // A consistent copy of every topic's statistics; `now_ns` updates interval rates.
  std::vector<TopicView> snapshot(int64_t now_ns);
  EpisodeSummary episodes();

 private:
  struct Slot {
    std::string name;
    std::mutex mutex;
    TopicStats stats;
  };
  template <class T>
  void watch(Participant& participant, std::string_view profile);

  std::vector<std::unique_ptr<Slot>> slots_;
  std::vector<std::thread> threads_;
  std::atomic<bool> stopping_{false};
  std::mutex episodes_mutex_;
  EpisodeSummary episodes_;
};

std::string render_table(const std::vector<Monitor::TopicView>& topics, const EpisodeSummary& episodes,
                         double elapsed_s);
std::string render_json(const std::vector<Monitor::TopicView>& topics, const EpisodeSummary& episodes, double elapsed_s,
                        uint32_t domain_id);

}  // namespace vpf::monitor
