#pragma once
// Helpers shared by the integration tests: a participant on a test's own domain,
// and collecting samples until a condition holds.

#include <chrono>
#include <functional>
#include <string>
#include <vector>

#include "pipeline/dds_options.h"
#include "pipeline/participant.h"
#include "pipeline/reader.h"

namespace vpf::testing {

inline DdsOptions test_dds(uint32_t domain_id) {
  DdsOptions options;
  options.domain_id = domain_id;
  options.profiles_file = default_profiles_file();
  options.participant_name = "vpf test";
  return options;
}

inline std::string domain_arg(uint32_t domain_id) { return std::to_string(domain_id); }

// Takes samples into `out` until done() or the timeout.
template <class T>
void collect(Reader<T>& reader, std::vector<Sample<T>>& out, const std::function<bool()>& done,
             std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (!done() && std::chrono::steady_clock::now() < deadline)
    reader.take_each([&](const Sample<T>& s) { out.push_back(s); }, std::chrono::milliseconds(20));
}

}  // namespace vpf::testing
