#pragma once
// Clocks, always in integer nanoseconds.

#include <chrono>
#include <cstdint>

namespace vpf {

inline int64_t wall_clock_ns() {  // comparable across processes (DDS source timestamps)
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::system_clock::now().time_since_epoch())
      .count();
}

inline int64_t steady_clock_ns() {  // for measuring durations within one process
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

}  // namespace vpf
