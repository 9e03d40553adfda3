#pragma once
// What a KUKA controller puts on the wire, for the emulator and tests: a valid <Rob>
// datagram, and the malformed kinds a gateway must survive (fuzz mode).

#include <cstdint>
#include <random>
#include <string>
#include <string_view>

#include "robot_gateway/rsi/rsi_message.h"

namespace vpf::gateway {

// A <Rob Type="KUKA"> datagram as KSS writes it (RIst, RSol, AIPos, ASPos, Delay, IPOC;
// MACur only when `motor_current` is set), values with 4 decimals. Written into `out`,
// reusing its capacity, so a warmed-up emulator cycle does not allocate.
void format_robot_datagram(const RobotFrame& frame, std::string& out);

enum class FuzzKind {
  kTruncated,  // a valid datagram cut at a random byte
  kOversized,  // 60 KB: a valid datagram padded with an unknown element
  kMissingIpoc,
  kNaN,         // RIst X="NaN"
  kInfinity,    // RIst Y="inf"
  kNonNumeric,  // RIst Z="abc"
  kWrongRoot,   // <Sen> instead of <Rob>
  kRandomBytes,
  kDuplicateIpoc,  // two <IPOC> elements with different values
};
inline constexpr int kFuzzKindCount = 9;
std::string_view to_string(FuzzKind kind);

// A malformed variant of `valid` (a datagram from format_robot_datagram).
std::string make_fuzz_datagram(FuzzKind kind, std::string_view valid, std::mt19937_64& rng);

}  // namespace vpf::gateway
