// Text and JSON views of a Monitor snapshot.
#include <cstdio>
#include <sstream>

#include "monitor/monitor.h"
#include "pipeline/message_names.h"

namespace vpf::monitor {
namespace {

std::string optional_uint(const std::optional<uint32_t>& value) {
  return value ? std::to_string(*value) : "-";
}

std::string fixed(double value, int decimals) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", decimals, value);
  return text;
}

std::string json_number(double value) {
  char text[64];
  std::snprintf(text, sizeof text, "%.9g", value);
  return text;
}

template <class T>
std::string json_optional(const std::optional<T>& value) {
  if (!value) return "null";
  if constexpr (std::is_floating_point_v<T>) return json_number(*value);
  return std::to_string(*value);
}


}  // namespace

// rate_hz: over the last refresh interval; mean_hz: between the first and last sample.
std::string render_table(const std::vector<Monitor::TopicView>& topics, const EpisodeSummary& episodes,
                         double elapsed_s) {
  std::ostringstream out;
  char line[256];
  std::snprintf(line, sizeof line, "vpf monitor  %.1f s\n%-20s %9s %9s %9s %8s %4s %5s %8s %7s %8s %11s\n",
                elapsed_s, "topic", "rate_hz", "mean_hz", "count", "lost", "wr", "env", "episode", "step", "reward",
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
    out << "; last: env " << e.env_id() << " episode " << e.episode() << " '" << e.path_name() << "' "
        << e.steps() << " steps, reward " << fixed(e.total_reward(), 1) << ", mean distance "
        << fixed(e.mean_distance_m() * 1000.0, 2) << " mm, " << end_reason_name(e.reason());
  }
  out << "\n";
  return out.str();
}

std::string render_json(const std::vector<Monitor::TopicView>& topics, const EpisodeSummary& episodes,
                        double elapsed_s, uint32_t domain_id) {
  std::ostringstream out;
  out << "{\"domain\":" << domain_id << ",\"duration_s\":" << json_number(elapsed_s) << ",\"topics\":{";
  for (size_t i = 0; i < topics.size(); ++i) {
    const auto& s = topics[i].stats;
    const auto& last = s.last();
    out << (i ? "," : "") << "\"" << topics[i].name << "\":{\"count\":" << s.count() << ",\"lost\":" << s.lost()
        << ",\"out_of_order\":" << s.out_of_order() << ",\"writers\":" << s.writers()
        << ",\"mean_rate_hz\":" << json_number(s.mean_rate_hz()) << ",\"last_env_id\":" << json_optional(last.env_id)
        << ",\"last_episode\":" << json_optional(last.episode) << ",\"last_step\":" << json_optional(last.step)
        << ",\"last_reward\":" << json_optional(last.reward) << ",\"last_distance_m\":" << json_optional(last.distance_m);
    if (s.reward_count()) out << ",\"mean_reward\":" << json_number(s.mean_reward());
    out << "}";
  }
  out << "},\"episodes\":{\"begun\":" << episodes.begun << ",\"ended\":" << episodes.ended << ",\"last_end\":";
  if (episodes.last_end) {
    const auto& e = *episodes.last_end;
    out << "{\"env_id\":" << e.env_id() << ",\"episode\":" << e.episode() << ",\"path\":\"" << e.path_name()
        << "\",\"direction\":" << e.direction() << ",\"steps\":" << e.steps()
        << ",\"total_reward\":" << json_number(e.total_reward())
        << ",\"mean_distance_m\":" << json_number(e.mean_distance_m()) << ",\"energy_j\":" << json_number(e.energy_j())
        << ",\"duration_s\":" << json_number(e.duration_s()) << ",\"reason\":\"" << end_reason_name(e.reason())
        << "\"}";
  } else {
    out << "null";
  }
  out << "}}\n";
  return out.str();
}

}  // namespace vpf::monitor
