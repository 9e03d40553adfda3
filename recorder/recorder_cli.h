#pragma once
// Pieces shared by `vpf record`, `vpf replay` and `vpf bag`.

#include <string>
#include <vector>

#include "recorder/topic_catalog.h"

namespace vpf::recorder {

// "vpf/observation,vpf/action" -> catalogue entries; an unknown name is a UsageError
// that lists the known ones. Empty text: every vpf topic except vpf/recorder_control
// and vpf/recorder_status (a recorder would record its own status).
std::vector<const TopicInfo*> parse_topic_list(const std::string& text);
std::vector<std::string> split_list(const std::string& text);
std::string joined_command_line(int argc, const char* const* argv);

}  // namespace vpf::recorder
