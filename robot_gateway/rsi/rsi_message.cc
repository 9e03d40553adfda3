// parse_robot_frame: the <Rob> datagram -> RobotFrame, on top of the allocation-free walker.
#include "robot_gateway/rsi/rsi_message.h"

#include "robot_gateway/rsi/rsi_xml.h"

namespace vpf::gateway {
namespace {

using xml::Element;
using xml::iequals;

constexpr std::array<std::string_view, 6> kPoseKeys{"X", "Y", "Z", "A", "B", "C"};
constexpr std::array<std::string_view, 6> kAxisKeys{"A1", "A2", "A3", "A4", "A5", "A6"};

// Reads the six attributes `keys` of `e`; every one required, every one a finite number.
ParseError read_six(const Element& e, const std::array<std::string_view, 6>& keys, std::array<double, 6>& out) {
  for (std::size_t i = 0; i < keys.size(); ++i) {
    const std::string_view* v = e.attribute(keys[i]);
    if (v == nullptr) return ParseError::kMissingField;
    if (!xml::parse_finite_double(*v, out[i])) return ParseError::kBadNumber;
  }
  return ParseError::kNone;
}

// Stores `value` into the optional slot; a second, different copy is a conflict.
template <typename T>
ParseError store(std::optional<T>& slot, const T& value) {
  if (slot.has_value() && !(*slot == value)) return ParseError::kDuplicateConflict;
  slot = value;
  return ParseError::kNone;
}

CartesianPose to_pose(const std::array<double, 6>& v) { return {v[0], v[1], v[2], v[3], v[4], v[5]}; }

class RobVisitor final : public xml::ElementVisitor {
 public:
  explicit RobVisitor(RobotFrame& out) : out_(out) {}

  bool on_element(const Element& e) override {
    if (e.depth == 0) {
      if (!iequals(e.name, "Rob")) error_ = ParseError::kWrongRoot;
      return error_ == ParseError::kNone;
    }
    if (e.depth != 1) return true;  // nothing RSI sends lives deeper; ignore it
    error_ = child(e);
    return error_ == ParseError::kNone;
  }

  ParseError finish() {
    if (error_ != ParseError::kNone) return error_;
    if (!ipoc_digits_.has_value()) return ParseError::kMissingIpoc;
    if (!actual_.has_value()) return ParseError::kMissingField;
    out_.actual = *actual_;
    out_.ipoc_text.assign(ipoc_digits_->data(), ipoc_digits_->size());
    return ParseError::kNone;
  }

  ParseError error_ = ParseError::kNone;

 private:
  ParseError child(const Element& e) {
    std::array<double, 6> v{};
    if (iequals(e.name, "IPOC")) {
      std::uint64_t ipoc = 0;
      std::string_view digits;
      if (!xml::parse_ipoc(e.text, ipoc, digits)) return ParseError::kBadIpoc;
      if (ipoc_digits_.has_value() && (*ipoc_digits_ != digits)) return ParseError::kDuplicateConflict;
      ipoc_digits_ = digits;
      out_.ipoc = ipoc;
      return ParseError::kNone;
    }
    const bool pose = iequals(e.name, "RIst") || iequals(e.name, "RSol");
    const bool axes = iequals(e.name, "AIPos") || iequals(e.name, "ASPos") || iequals(e.name, "MACur");
    if (pose || axes) {
      if (const ParseError err = read_six(e, pose ? kPoseKeys : kAxisKeys, v); err != ParseError::kNone) return err;
      if (iequals(e.name, "RIst")) return store(actual_, to_pose(v));
      if (iequals(e.name, "RSol")) return store(out_.setpoint, to_pose(v));
      if (iequals(e.name, "AIPos")) return store(out_.axis_actual_deg, v);
      if (iequals(e.name, "ASPos")) return store(out_.axis_setpoint_deg, v);
      return store(out_.motor_current, v);
    }
    if (iequals(e.name, "Delay")) {
      const std::string_view* d = e.attribute("D");
      if (d == nullptr) return ParseError::kMissingField;
      int delay = 0;
      if (!xml::parse_int(*d, delay)) return ParseError::kBadNumber;
      return store(out_.delay, delay);
    }
    return ParseError::kNone;  // unknown elements (ETemp, Tech.C1, user signals...) ignored
  }

  RobotFrame& out_;
  std::optional<CartesianPose> actual_;
  std::optional<std::string_view> ipoc_digits_;
};

}  // namespace

std::string_view to_string(ParseError error) {
  switch (error) {
    case ParseError::kNone:
      return "ok";
    case ParseError::kEmpty:
      return "empty datagram";
    case ParseError::kTooLarge:
      return "datagram larger than 8192 bytes";
    case ParseError::kMalformed:
      return "not well-formed XML (truncated, bad syntax or trailing bytes)";
    case ParseError::kTooDeep:
      return "elements nested too deeply";
    case ParseError::kTooManyAttributes:
      return "too many attributes on one element";
    case ParseError::kDuplicateConflict:
      return "attribute or element repeated with a different value";
    case ParseError::kWrongRoot:
      return "wrong root element";
    case ParseError::kMissingIpoc:
      return "no <IPOC> element";
    case ParseError::kBadIpoc:
      return "IPOC is not an unsigned decimal number";
    case ParseError::kMissingField:
      return "a required element or attribute is missing";
    case ParseError::kBadNumber:
      return "a value is not a finite number";
  }
  return "unknown error";
}

// Shared by both parsers: size checks, walk, and walker errors mapped to ParseError.
ParseError walk_datagram(std::string_view datagram, xml::ElementVisitor& visitor, const ParseError& visitor_error) {
  if (datagram.empty()) return ParseError::kEmpty;
  if (datagram.size() > kMaxDatagramBytes) return ParseError::kTooLarge;
  switch (xml::walk(datagram, visitor)) {
    case xml::WalkError::kNone:
      return ParseError::kNone;
    case xml::WalkError::kMalformed:
      return ParseError::kMalformed;
    case xml::WalkError::kTooDeep:
      return ParseError::kTooDeep;
    case xml::WalkError::kTooManyAttributes:
      return ParseError::kTooManyAttributes;
    case xml::WalkError::kDuplicateAttribute:
      return ParseError::kDuplicateConflict;
    case xml::WalkError::kVisitor:
      return visitor_error;
  }
  return ParseError::kMalformed;
}

ParseError parse_robot_frame(std::string_view datagram, RobotFrame& out, std::string_view* message) {
  std::string keep = std::move(out.ipoc_text);  // reuse its capacity
  keep.clear();
  out = RobotFrame{};
  out.ipoc_text = std::move(keep);
  RobVisitor visitor(out);
  ParseError err = walk_datagram(datagram, visitor, visitor.error_);
  if (err == ParseError::kNone) err = visitor.finish();
  if (message != nullptr) *message = to_string(err);
  return err;
}

ParseResult parse_robot_frame(std::string_view datagram) {
  ParseResult r;
  r.error = parse_robot_frame(datagram, r.frame, &r.message);
  return r;
}

}  // namespace vpf::gateway
