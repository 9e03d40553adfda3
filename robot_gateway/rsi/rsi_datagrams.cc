#include "robot_gateway/rsi/rsi_datagrams.h"

#include <charconv>

namespace vpf::gateway {
namespace {

void put_number(std::string& out, double v) {
  char tmp[48];
  const auto [end, ec] = std::to_chars(tmp, tmp + sizeof tmp, v, std::chars_format::fixed, 4);
  if (ec == std::errc()) out.append(tmp, end);
}

void put_six(std::string& out, std::string_view element, const char* const keys[6], const double v[6]) {
  out += '<';
  out += element;
  for (int i = 0; i < 6; ++i) {
    out += ' ';
    out += keys[i];
    out += "=\"";
    put_number(out, v[i]);
    out += '"';
  }
  out += "/>";
}

void put_pose(std::string& out, std::string_view element, const CartesianPose& p) {
  static const char* const keys[6] = {"X", "Y", "Z", "A", "B", "C"};
  const double v[6] = {p.x_mm, p.y_mm, p.z_mm, p.a_deg, p.b_deg, p.c_deg};
  put_six(out, element, keys, v);
}

void put_axes(std::string& out, std::string_view element, const std::array<double, 6>& a) {
  static const char* const keys[6] = {"A1", "A2", "A3", "A4", "A5", "A6"};
  put_six(out, element, keys, a.data());
}

// Replaces the first `from` in s by `to` (the fuzz kinds are small edits of a valid datagram).
std::string replaced(std::string_view s, std::string_view from, std::string_view to) {
  std::string out(s);
  const std::size_t at = out.find(from);
  if (at != std::string::npos) out.replace(at, from.size(), to);
  return out;
}

// The value of attribute `key` (e.g. ` X="`) of RIst, replaced by `value`.
std::string with_rist_value(std::string_view valid, std::string_view key, std::string_view value) {
  std::string out(valid);
  const std::size_t rist = out.find("<RIst");
  const std::size_t at = rist == std::string::npos ? rist : out.find(key, rist);
  if (at == std::string::npos) return out;
  const std::size_t from = at + key.size();
  const std::size_t to = out.find('"', from);
  if (to != std::string::npos) out.replace(from, to - from, value);
  return out;
}

}  // namespace

void format_robot_datagram(const RobotFrame& f, std::string& out) {
  out.clear();
  out += "<Rob Type=\"KUKA\">";
  put_pose(out, "RIst", f.actual);
  put_pose(out, "RSol", f.setpoint.value_or(f.actual));
  put_axes(out, "AIPos", f.axis_actual_deg.value_or(std::array<double, 6>{}));
  put_axes(out, "ASPos", f.axis_setpoint_deg.value_or(f.axis_actual_deg.value_or(std::array<double, 6>{})));
  if (f.motor_current) put_axes(out, "MACur", *f.motor_current);
  char tmp[24];
  out += "<Delay D=\"";
  out.append(tmp, std::to_chars(tmp, tmp + sizeof tmp, f.delay.value_or(0)).ptr);
  out += "\"/><IPOC>";
  out.append(tmp, std::to_chars(tmp, tmp + sizeof tmp, f.ipoc).ptr);
  out += "</IPOC></Rob>";
}

std::string_view to_string(FuzzKind kind) {
  switch (kind) {
    case FuzzKind::kTruncated:
      return "truncated";
    case FuzzKind::kOversized:
      return "oversized";
    case FuzzKind::kMissingIpoc:
      return "missing-ipoc";
    case FuzzKind::kNaN:
      return "nan";
    case FuzzKind::kInfinity:
      return "inf";
    case FuzzKind::kNonNumeric:
      return "non-numeric";
    case FuzzKind::kWrongRoot:
      return "wrong-root";
    case FuzzKind::kRandomBytes:
      return "random-bytes";
    case FuzzKind::kDuplicateIpoc:
      return "duplicate-ipoc";
  }
  return "unknown";
}

std::string make_fuzz_datagram(FuzzKind kind, std::string_view valid, std::mt19937_64& rng) {
  switch (kind) {
    case FuzzKind::kTruncated: {
      const std::size_t n = valid.empty() ? 0 : std::uniform_int_distribution<std::size_t>(1, valid.size() - 1)(rng);
      return std::string(valid.substr(0, n));
    }
    case FuzzKind::kOversized:
      return replaced(valid, "</Rob>", "<Pad>" + std::string(60 * 1024, 'x') + "</Pad></Rob>");
    case FuzzKind::kMissingIpoc: {
      std::string out(valid);
      const std::size_t from = out.find("<IPOC>");
      const std::size_t to = out.find("</IPOC>");
      if (from != std::string::npos && to != std::string::npos) out.erase(from, to + 7 - from);
      return out;
    }
    case FuzzKind::kNaN:
      return with_rist_value(valid, " X=\"", "NaN");
    case FuzzKind::kInfinity:
      return with_rist_value(valid, " Y=\"", "inf");
    case FuzzKind::kNonNumeric:
      return with_rist_value(valid, " Z=\"", "abc");
    case FuzzKind::kWrongRoot:
      return replaced(replaced(valid, "<Rob", "<Sen"), "</Rob>", "</Sen>");
    case FuzzKind::kRandomBytes: {
      std::string out(std::uniform_int_distribution<std::size_t>(1, 600)(rng), '\0');
      for (char& c : out) c = static_cast<char>(std::uniform_int_distribution<int>(0, 255)(rng));
      return out;
    }
    case FuzzKind::kDuplicateIpoc:
      return replaced(valid, "</Rob>", "<IPOC>18446744073709551615</IPOC></Rob>");
  }
  return std::string(valid);
}

}  // namespace vpf::gateway
