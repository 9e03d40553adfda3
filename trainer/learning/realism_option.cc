#include "trainer/learning/realism_option.h"

#include <cstdio>
#include <cstdlib>

#include "sim_publisher/env/realism.h"

namespace vpf::trainer {

std::string checked_realism(const std::string& text) {
  if (text == "help") {
    std::fputs(sim::realism_help_text().c_str(), stdout);
    std::fflush(stdout);
    std::exit(0);
  }
  sim::parse_realism(text);  // throws UsageError for a bad name, key or value
  return text;
}

}  // namespace vpf::trainer
