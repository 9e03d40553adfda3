#pragma once
// KUKA RSI (Ethernet, XML over UDP) messages as plain structs, and their pure conversion:
// the controller's <Rob> datagram -> RobotFrame, a Correction -> the <Sen> reply. No sockets
// here; the gateway and the emulator (rsi_emulator.h) do the transport.
//
// A <Rob> datagram as KUKA sends it every cycle (4 ms IPO_FAST, or 12 ms):
//   <Rob Type="KUKA">
//     <RIst X="445.0" Y="0.0" Z="890.0" A="180.0" B="0.0" C="180.0"/>   actual TCP, mm / deg
//     <RSol X=... />                                                      set TCP (optional)
//     <AIPos A1="0.0" ... A6="0.0"/>  <ASPos .../>                        axis angles, deg
//     <MACur A1=... A6=.../>                                              motor currents (opt.)
//     <Delay D="0"/>                                                      late packets (opt.)
//     <IPOC>4208163</IPOC>                                                cycle stamp, echoed
//   </Rob>

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace vpf::gateway {

// A TCP pose in the robot base frame as RSI writes it: mm and KUKA ZYX Euler angles in deg.
struct CartesianPose {
  double x_mm = 0, y_mm = 0, z_mm = 0;
  double a_deg = 0, b_deg = 0, c_deg = 0;
  bool operator==(const CartesianPose&) const = default;
};

struct RobotFrame {
  std::uint64_t ipoc = 0;
  CartesianPose actual;                                    // RIst (required)
  std::optional<CartesianPose> setpoint;                   // RSol
  std::optional<std::array<double, 6>> axis_actual_deg;    // AIPos A1..A6
  std::optional<std::array<double, 6>> axis_setpoint_deg;  // ASPos A1..A6
  std::optional<std::array<double, 6>> motor_current;      // MACur A1..A6 (controller units)
  std::optional<int> delay;                                // Delay D: packets late so far
  std::string ipoc_text;                                   // the IPOC digits verbatim, to echo in the reply
};

// One cycle's RKorr in relative mode: mm and deg to add to the path in this cycle.
struct Correction {
  double x_mm = 0, y_mm = 0, z_mm = 0;
  double a_deg = 0, b_deg = 0, c_deg = 0;
};

enum class ParseError {
  kNone,
  kEmpty,
  kTooLarge,   // over kMaxDatagramBytes
  kMalformed,  // not well-formed: truncated, bad syntax, random bytes, trailing bytes
  kTooDeep,
  kTooManyAttributes,
  kDuplicateConflict,  // an attribute or element given twice with different values
  kWrongRoot,          // not <Rob> (or not <Sen> for a reply)
  kMissingIpoc,
  kBadIpoc,       // not an unsigned 64-bit decimal number
  kMissingField,  // RIst absent, or an element without one of its attributes
  kBadNumber,     // non-numeric, NaN or infinite value
};

std::string_view to_string(ParseError error);

// A real RSI datagram is well under 2 KB; anything over this is refused unread.
inline constexpr std::size_t kMaxDatagramBytes = 8192;

struct ParseResult {
  ParseError error = ParseError::kNone;
  std::string_view message;  // static text, never allocated
  RobotFrame frame;          // meaningful only when ok()
  bool ok() const { return error == ParseError::kNone; }
};

// Tolerant parse of a <Rob> datagram: element and attribute names case-insensitive, any
// whitespace, any attribute order, single or double quotes, unknown elements/attributes
// ignored. Never throws; never reads outside `datagram`.
ParseResult parse_robot_frame(std::string_view datagram);

// The same into a caller-owned frame: after the first call it reuses ipoc_text's capacity,
// so the cycle thread parses without allocating. `out` is unspecified on error.
ParseError parse_robot_frame(std::string_view datagram, RobotFrame& out, std::string_view* message = nullptr);

// ---- the reply ----

// Longest reply the formatter writes for |values| < 1e9 mm/deg and a 20-digit IPOC.
inline constexpr std::size_t kMaxReplyBytes = 512;

// `<Sen Type="ImFree"><RKorr X="0.0000" Y=".." Z=".." A=".." B=".." C=".."/><IPOC>..</IPOC></Sen>`:
// four fixed decimals, '.' as decimal point whatever the locale. Writes into `out` without
// allocating and returns the length; returns 0 (nothing usable) when capacity is too small,
// ipoc_text is not 1-20 decimal digits, sen_type is empty or holds '"', '<', '&' or '>', or a
// value is not finite or |value| >= 1e9.
std::size_t format_sensor_reply(const Correction& c, std::string_view ipoc_text, std::string_view sen_type, char* out,
                                std::size_t capacity);

// Convenience form; returns "" where the buffer form returns 0.
std::string format_sensor_reply(const Correction& c, std::string_view ipoc_text, std::string_view sen_type = "ImFree");

// The controller side's view of a reply (used by the emulator and tests). RKorr is
// optional in RSI (no correction this cycle) and reads as zeros when absent.
struct SensorReply {
  std::uint64_t ipoc = 0;
  Correction correction;
  std::string ipoc_text;
};
ParseError parse_sensor_reply(std::string_view datagram, SensorReply& out);

}  // namespace vpf::gateway
