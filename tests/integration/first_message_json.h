#pragma once
// The "first TOPIC: {...}" line that tests/mcap_js/check_mcap.mjs and check_bridge.mjs print.

#include <string>

#include "pipeline/json.h"

namespace vpf::testing {

inline Json first_message(const std::string& output, const std::string& topic) {
  const std::string prefix = "first " + topic + ": ";
  const size_t at = output.find(prefix);
  if (at == std::string::npos) return {};
  const size_t end = output.find('\n', at);
  return parse_json(output.substr(at + prefix.size(), end - at - prefix.size()), topic);
}

}  // namespace vpf::testing
