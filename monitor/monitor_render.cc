// Text and JSON views of a Monitor snapshot.
#include <cstdio>
#include <sstream>

#include "monitor/monitor.h"
#include "pipeline/json.h"
#include "pipeline/message_names.h"

namespace vpf::monitor {
namespace {

std::string optional_uint(const std::optional<uint32_t>& value) { return value ? std::to_string(*value) : "-"; }

std::string fixed(double value, int decimals) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", decimals, value);
  return text;
}

template <class T>
Json json_optional(const std::optional<T>& value) {
  return value ? Json(*value) : Json(nullptr);
}

}  // namespace

// rate_hz: over the last refresh interval; mean_hz: between the first and last sample.
std::string render_table(const std::vector<Monitor::TopicView>& topics, const EpisodeSummary& episodes,
                         double elapsed_s) {
  std::ostringstream out;
  char line[256];
  std::snprintf(line, sizeof line, "vpf monitor  %.1f s\n%-20s %9s %9s %9s %8s %4s %5s %8s %7s %8s %11s\n", elapsed_s,
                "topic", "rate_hz", "mean_hz", "count", "lost", "wr", "env", "episode", "step", "reward",
                "distance_mm");
  out << line;
  for (const auto& topic : topics) {
    const auto& last = topic.stats.last();
    std::snprintf(line, sizeof line, "%-20s %9s %9s %9llu %8llu %4zu %5s %8s %7s %8s %11s\n", topic.name.c_str(),
                  fixed(topic.interval_rate_hz, 1).c_str(), fixed(topic.stats.mean_rate_hz(), 1).c_str(),
                  static_cast<unsigned long long>(topic.stats.count()),
                  static_cast<unsigned long long>(topic.stats.lost()), topic.stats.writers(),
                  optional_uint(last.env_id).c_str(), optional_uint(last.episode).c_str(),
                  optional_uint(last.step).c_str(), last.reward ? fixed(*last.reward, 1).c_str() : "-",
                  last.distance_m ? fixed(*last.distance_m * 1000.0, 2).c_str() : "-");
    out << line;
  }
  out << "episodes: " << episodes.begun << " begun, " << episodes.ended << " ended";
  if (episodes.last_end) {
    const auto& e = *episodes.last_end;
    out << "; last: env " << e.env_id() << " episode " << e.episode() << " '" << e.path_name() << "' " << e.steps()
        << " steps, reward " << fixed(e.total_reward(), 1) << ", mean distance "
        << fixed(e.mean_distance_m() * 1000.0, 2) << " mm, " << end_reason_name(e.reason());
  }
  out << "\n";
  return out.str();
}

std::string render_json(const std::vector<Monitor::TopicView>& topics, const EpisodeSummary& episodes, double elapsed_s,
                        uint32_t domain_id) {
  Json by_topic = Json::object();
  for (const auto& topic : topics) {
    const auto& s = topic.stats;
    const auto& last = s.last();
    Json t{{"count", s.count()},
           {"lost", s.lost()},
           {"out_of_order", s.out_of_order()},
           {"writers", s.writers()},
           {"mean_rate_hz", s.mean_rate_hz()},
           {"last_env_id", json_optional(last.env_id)},
           {"last_episode", json_optional(last.episode)},
           {"last_step", json_optional(last.step)},
           {"last_reward", json_optional(last.reward)},
           {"last_distance_m", json_optional(last.distance_m)}};
    if (s.reward_count()) t["mean_reward"] = s.mean_reward();
    by_topic[topic.name] = std::move(t);
  }
  Json last_end = nullptr;
  if (episodes.last_end) {
    const auto& e = *episodes.last_end;
    last_end = Json{{"env_id", e.env_id()},
                    {"episode", e.episode()},
                    {"path", e.path_name()},
                    {"direction", e.direction()},
                    {"steps", e.steps()},
                    {"total_reward", e.total_reward()},
                    {"mean_distance_m", e.mean_distance_m()},
                    {"energy_j", e.energy_j()},
                    {"duration_s", e.duration_s()},
                    {"reason", end_reason_name(e.reason())}};
  }
  const Json doc{
      {"domain", domain_id},
      {"duration_s", elapsed_s},
      {"topics", std::move(by_topic)},
      {"episodes", {{"begun", episodes.begun}, {"ended", episodes.ended}, {"last_end", std::move(last_end)}}}};
  return dump_json(doc, -1, "vpf monitor --json") + "\n";
}

}  // namespace vpf::monitor
