#include "pipeline/command_main.h"

#include <unistd.h>

#include <cstdio>
#include <exception>
#include <iostream>

#include <fastdds/dds/log/Log.hpp>

#include "pipeline/errors.h"

namespace vpf {

int run_command(const std::string& command, const std::function<int()>& body) {
  try {
    return body();
  } catch (const UsageError& e) {
    std::fprintf(stderr, "%s: %s (see '%s --help')\n", command.c_str(), e.what(), command.c_str());
    return kExitUsage;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: error: %s\n", command.c_str(), e.what());
    return kExitError;
  }
}

void exit_skipping_teardown(int code) {
  eprosima::fastdds::dds::Log::Flush();
  std::cout.flush();
  std::cerr.flush();
  std::fflush(nullptr);
  ::_exit(code);
}

}  // namespace vpf
