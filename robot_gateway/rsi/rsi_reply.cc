// The <Sen> reply: formatting (gateway side, allocation-free) and parsing (controller side,
// for the emulator and tests).
#include <charconv>
#include <cmath>
#include <cstring>

#include "robot_gateway/rsi/rsi_message.h"
#include "robot_gateway/rsi/rsi_xml.h"

namespace vpf::gateway {
namespace {

// Appends to a fixed buffer; remembers overflow instead of writing past the end.
class Writer {
 public:
  Writer(char* out, std::size_t capacity) : out_(out), cap_(capacity) {}
  void put(std::string_view s) {
    if (!ok_ || s.size() > cap_ - len_) {
      ok_ = false;
      return;
    }
    std::memcpy(out_ + len_, s.data(), s.size());
    len_ += s.size();
  }
  void put_fixed4(double v) {
    if (std::abs(v) < 0.00005) v = 0.0;  // no "-0.0000"
    char tmp[32];
    const auto [end, ec] = std::to_chars(tmp, tmp + sizeof tmp, v, std::chars_format::fixed, 4);
    if (ec != std::errc()) {
      ok_ = false;
      return;
    }
    put(std::string_view(tmp, static_cast<std::size_t>(end - tmp)));
  }
  std::size_t result() const { return ok_ ? len_ : 0; }

 private:
  char* out_;
  std::size_t cap_;
  std::size_t len_ = 0;
  bool ok_ = true;
};

bool valid_sen_type(std::string_view t) {
  return !t.empty() && t.size() <= 64 && t.find_first_of("\"<>&") == std::string_view::npos;
}

class SenVisitor final : public xml::ElementVisitor {
 public:
  explicit SenVisitor(SensorReply& out) : out_(out) {}
  bool on_element(const xml::Element& e) override {
    if (e.depth == 0) {
      if (!xml::iequals(e.name, "Sen")) error_ = ParseError::kWrongRoot;
    } else if (e.depth == 1 && xml::iequals(e.name, "IPOC")) {
      std::string_view digits;
      if (!xml::parse_ipoc(e.text, out_.ipoc, digits))
        error_ = ParseError::kBadIpoc;
      else if (seen_ipoc_ && digits != out_.ipoc_text)
        error_ = ParseError::kDuplicateConflict;
      else {
        out_.ipoc_text.assign(digits.data(), digits.size());
        seen_ipoc_ = true;
      }
    } else if (e.depth == 1 && xml::iequals(e.name, "RKorr")) {
      double* fields[6] = {&out_.correction.x_mm,  &out_.correction.y_mm,  &out_.correction.z_mm,
                           &out_.correction.a_deg, &out_.correction.b_deg, &out_.correction.c_deg};
      const char* keys[6] = {"X", "Y", "Z", "A", "B", "C"};
      for (int i = 0; i < 6 && error_ == ParseError::kNone; ++i) {
        const std::string_view* v = e.attribute(keys[i]);  // an absent axis means 0
        if (v != nullptr && !xml::parse_finite_double(*v, *fields[i])) error_ = ParseError::kBadNumber;
      }
    }
    return error_ == ParseError::kNone;
  }
  ParseError error_ = ParseError::kNone;
  bool seen_ipoc_ = false;

 private:
  SensorReply& out_;
};

}  // namespace

std::size_t format_sensor_reply(const Correction& c, std::string_view ipoc_text, std::string_view sen_type, char* out,
                                std::size_t capacity) {
  std::uint64_t ipoc = 0;
  std::string_view digits;
  if (out == nullptr || !xml::parse_ipoc(ipoc_text, ipoc, digits) || digits.size() != ipoc_text.size() ||
      !valid_sen_type(sen_type)) {
    return 0;
  }
  const double values[6] = {c.x_mm, c.y_mm, c.z_mm, c.a_deg, c.b_deg, c.c_deg};
  const char* names[6] = {"<RKorr X=\"", "\" Y=\"", "\" Z=\"", "\" A=\"", "\" B=\"", "\" C=\""};
  Writer w(out, capacity);
  w.put("<Sen Type=\"");
  w.put(sen_type);
  w.put("\">");
  for (int i = 0; i < 6; ++i) {
    if (!std::isfinite(values[i]) || std::abs(values[i]) >= 1e9) return 0;
    w.put(names[i]);
    w.put_fixed4(values[i]);
  }
  w.put("\"/><IPOC>");
  w.put(ipoc_text);
  w.put("</IPOC></Sen>");
  return w.result();
}

std::string format_sensor_reply(const Correction& c, std::string_view ipoc_text, std::string_view sen_type) {
  char buffer[kMaxReplyBytes];
  const std::size_t n = format_sensor_reply(c, ipoc_text, sen_type, buffer, sizeof buffer);
  return std::string(buffer, n);
}

ParseError parse_sensor_reply(std::string_view datagram, SensorReply& out) {
  out.ipoc = 0;
  out.correction = Correction{};
  out.ipoc_text.clear();
  SenVisitor visitor(out);
  const ParseError err = walk_datagram(datagram, visitor, visitor.error_);
  if (err != ParseError::kNone) return err;
  return visitor.seen_ipoc_ ? ParseError::kNone : ParseError::kMissingIpoc;
}

}  // namespace vpf::gateway
