#pragma once
// A minimal, bounds-checked XML walker for RSI datagrams: no allocation, no exceptions, no
// entity expansion. It exists because an RSI datagram must be parsed inside the 4 ms cycle,
// and a general XML library allocates and accepts far more than RSI ever sends.
// Internal to vpf_rsi: use parse_robot_frame / parse_sensor_reply (rsi_message.h).

#include <array>
#include <cstddef>
#include <cstdint>
#include <string_view>

namespace vpf::gateway::xml {

struct Attribute {
  std::string_view name;
  std::string_view value;  // raw text between the quotes
};

inline constexpr std::size_t kMaxAttributes = 16;  // RSI elements carry at most 12
inline constexpr std::size_t kMaxDepth = 8;        // RSI documents are 2 levels deep

struct Element {
  std::string_view name;
  std::array<Attribute, kMaxAttributes> attributes{};
  std::size_t attribute_count = 0;
  std::string_view text;  // content of a leaf element (empty when it has child elements)
  std::size_t depth = 0;  // 0 = root

  // Case-insensitive attribute lookup; nullptr when absent.
  const std::string_view* attribute(std::string_view attribute_name) const;
};

enum class WalkError { kNone, kMalformed, kTooDeep, kTooManyAttributes, kDuplicateAttribute, kVisitor };

// Receives every element once it is complete (at its end tag, or at "/>"), children
// before their parent. Returning false stops the walk with WalkError::kVisitor.
class ElementVisitor {
 public:
  virtual ~ElementVisitor() = default;
  virtual bool on_element(const Element& element) = 0;
};

// Walks one whole document: optional prolog, comments and processing instructions, exactly
// one root element, nothing but whitespace/comments after it. Element names and end tags
// must match (case-insensitively); a repeated attribute with the same value is tolerated,
// with a different value it is kDuplicateAttribute.
WalkError walk(std::string_view document, ElementVisitor& visitor);

bool iequals(std::string_view a, std::string_view b);

// Value parsing shared by the <Rob> and <Sen> parsers. Surrounding whitespace is allowed,
// a leading '+' too; NaN, infinities, hex and trailing characters are not.
bool parse_finite_double(std::string_view text, double& out);
bool parse_int(std::string_view text, int& out);
// 1-20 decimal digits that fit uint64; `digits` gets the trimmed text (for the echo).
bool parse_ipoc(std::string_view text, std::uint64_t& out, std::string_view& digits);

}  // namespace vpf::gateway::xml

#include "robot_gateway/rsi/rsi_message.h"

namespace vpf::gateway {
// Size checks, then walk; walker errors mapped to ParseError. `visitor_error` is read after
// the walk (hence a reference): it is what the visitor recorded when it stopped the walk.
ParseError walk_datagram(std::string_view datagram, xml::ElementVisitor& visitor, const ParseError& visitor_error);
}  // namespace vpf::gateway
