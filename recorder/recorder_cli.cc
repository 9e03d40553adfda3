#include "recorder/recorder_cli.h"

#include <sstream>

#include "pipeline/errors.h"

namespace vpf::recorder {

std::vector<std::string> split_list(const std::string& text) {
  std::vector<std::string> items;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ','))
    if (!item.empty()) items.push_back(item);
  return items;
}

std::vector<const TopicInfo*> parse_topic_list(const std::string& text) {
  std::vector<const TopicInfo*> topics;
  if (text.empty()) {  // every data topic; the recorder's own control/status only on request
    for (const auto& t : vpf_topics())
      if (t.topic.rfind("vpf/recorder_", 0) != 0) topics.push_back(&t);
    return topics;
  }
  for (const auto& name : split_list(text)) {
    const TopicInfo* topic = find_topic(name);
    if (!topic) throw UsageError("unknown topic '" + name + "'; vpf topics are: " + known_topic_names());
    topics.push_back(topic);
  }
  return topics;
}

std::string joined_command_line(int argc, const char* const* argv) {
  std::string line;
  for (int i = 0; i < argc; ++i) line += (i ? " " : "") + std::string(argv[i]);
  return line;
}

}  // namespace vpf::recorder
