#include "robot_gateway/rsi/rsi_xml.h"

#include <charconv>
#include <cmath>

namespace vpf::gateway::xml {
namespace {

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; }
bool is_name_start(char c) { return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || c == '_' || c == ':'; }
bool is_name_char(char c) { return is_name_start(c) || (c >= '0' && c <= '9') || c == '-' || c == '.'; }
char lower(char c) { return (c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : c; }

// The cursor: every read goes through peek()/starts_with(), which check the bounds.
class Cursor {
 public:
  explicit Cursor(std::string_view s) : s_(s) {}
  bool done() const { return i_ >= s_.size(); }
  char peek() const { return done() ? '\0' : s_[i_]; }
  bool starts_with(std::string_view p) const { return s_.substr(i_).starts_with(p); }
  void advance(std::size_t n) { i_ = (n > s_.size() - i_) ? s_.size() : i_ + n; }
  void skip_space() {
    while (!done() && is_space(s_[i_])) ++i_;
  }
  std::size_t pos() const { return i_; }
  std::string_view slice(std::size_t from, std::size_t to) const { return s_.substr(from, to - from); }
  // Moves past the next occurrence of `end`; false (cursor at end) when there is none.
  bool skip_past(std::string_view end) {
    const std::size_t at = s_.find(end, i_);
    if (at == std::string_view::npos) {
      i_ = s_.size();
      return false;
    }
    i_ = at + end.size();
    return true;
  }
  std::string_view name() {
    const std::size_t from = i_;
    if (done() || !is_name_start(s_[i_])) return {};
    while (!done() && is_name_char(s_[i_])) ++i_;
    return slice(from, i_);
  }
  std::size_t find(char c) const { return s_.find(c, i_); }

 private:
  std::string_view s_;
  std::size_t i_ = 0;
};

// Skips comments and processing instructions (and whitespace) outside of tags.
bool skip_misc(Cursor& c) {
  for (;;) {
    c.skip_space();
    if (c.starts_with("<?")) {
      if (!c.skip_past("?>")) return false;
    } else if (c.starts_with("<!--")) {
      if (!c.skip_past("-->")) return false;
    } else {
      return true;
    }
  }
}

// Parses "<name attr='v' ...>" or ".../>" with the cursor on '<'.
WalkError parse_start_tag(Cursor& c, Element& e, bool& self_closing) {
  c.advance(1);
  e.name = c.name();
  e.attribute_count = 0;
  e.text = {};
  if (e.name.empty()) return WalkError::kMalformed;
  for (;;) {
    c.skip_space();
    if (c.starts_with("/>")) {
      c.advance(2);
      self_closing = true;
      return WalkError::kNone;
    }
    if (c.peek() == '>') {
      c.advance(1);
      self_closing = false;
      return WalkError::kNone;
    }
    const std::string_view name = c.name();
    if (name.empty()) return WalkError::kMalformed;
    c.skip_space();
    if (c.peek() != '=') return WalkError::kMalformed;
    c.advance(1);
    c.skip_space();
    const char quote = c.peek();
    if (quote != '"' && quote != '\'') return WalkError::kMalformed;
    c.advance(1);
    const std::size_t from = c.pos();
    const std::size_t to = c.find(quote);
    if (to == std::string_view::npos) return WalkError::kMalformed;
    const std::string_view value = c.slice(from, to);
    if (value.find('<') != std::string_view::npos) return WalkError::kMalformed;
    c.advance(to - from + 1);
    if (const std::string_view* seen = e.attribute(name)) {
      if (*seen != value) return WalkError::kDuplicateAttribute;
      continue;  // an identical repeat says nothing new
    }
    if (e.attribute_count == kMaxAttributes) return WalkError::kTooManyAttributes;
    e.attributes[e.attribute_count++] = Attribute{name, value};
  }
}

}  // namespace

bool iequals(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (lower(a[i]) != lower(b[i])) return false;
  }
  return true;
}

const std::string_view* Element::attribute(std::string_view attribute_name) const {
  for (std::size_t i = 0; i < attribute_count; ++i) {
    if (iequals(attributes[i].name, attribute_name)) return &attributes[i].value;
  }
  return nullptr;
}

WalkError walk(std::string_view document, ElementVisitor& visitor) {
  struct Open {
    Element element;
    std::size_t content_start = 0;
    bool has_child = false;
  };
  std::array<Open, kMaxDepth> stack;
  std::size_t depth = 0;
  Cursor c(document);
  if (!skip_misc(c) || c.peek() != '<') return WalkError::kMalformed;
  bool root_done = false;
  while (!root_done) {
    if (c.peek() != '<') {  // text: only leaf text is kept, found from content_start below
      const std::size_t lt = c.find('<');
      if (lt == std::string_view::npos || depth == 0) return WalkError::kMalformed;
      c.advance(lt - c.pos());
    }
    if (c.starts_with("<!--")) {
      if (!c.skip_past("-->")) return WalkError::kMalformed;
    } else if (c.starts_with("<?")) {
      if (!c.skip_past("?>")) return WalkError::kMalformed;
    } else if (c.starts_with("</")) {
      if (depth == 0) return WalkError::kMalformed;
      const std::size_t lt = c.pos();
      c.advance(2);
      const std::string_view name = c.name();
      c.skip_space();
      if (c.peek() != '>') return WalkError::kMalformed;
      c.advance(1);
      Open& open = stack[depth - 1];
      if (!iequals(name, open.element.name)) return WalkError::kMalformed;
      if (!open.has_child) open.element.text = c.slice(open.content_start, lt);
      if (!visitor.on_element(open.element)) return WalkError::kVisitor;
      --depth;
      if (depth == 0)
        root_done = true;
      else
        stack[depth - 1].has_child = true;
    } else if (c.starts_with("<!")) {
      return WalkError::kMalformed;  // CDATA / DOCTYPE: never sent by RSI
    } else {
      if (depth == kMaxDepth) return WalkError::kTooDeep;
      Open& open = stack[depth];
      open.has_child = false;
      bool self_closing = false;
      if (const WalkError e = parse_start_tag(c, open.element, self_closing); e != WalkError::kNone) return e;
      open.element.depth = depth;
      if (self_closing) {
        if (!visitor.on_element(open.element)) return WalkError::kVisitor;
        if (depth == 0)
          root_done = true;
        else
          stack[depth - 1].has_child = true;
      } else {
        open.content_start = c.pos();
        ++depth;
      }
    }
  }
  if (!skip_misc(c) || !c.done()) return WalkError::kMalformed;  // trailing bytes
  return WalkError::kNone;
}

namespace {
std::string_view trim(std::string_view t) {
  while (!t.empty() && is_space(t.front())) t.remove_prefix(1);
  while (!t.empty() && is_space(t.back())) t.remove_suffix(1);
  return t;
}
std::string_view without_plus(std::string_view t) {
  if (t.size() > 1 && t[0] == '+' && t[1] != '-') t.remove_prefix(1);
  return t;
}
}  // namespace

bool parse_finite_double(std::string_view text, double& out) {
  text = without_plus(trim(text));
  if (text.empty()) return false;
  // from_chars reads "nan"/"inf" and would accept them; only digits, sign, '.', exponent here.
  for (char ch : text) {
    const bool ok = (ch >= '0' && ch <= '9') || ch == '-' || ch == '.' || ch == 'e' || ch == 'E' || ch == '+';
    if (!ok) return false;
  }
  double v = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || end != text.data() + text.size() || !std::isfinite(v)) return false;
  out = v;
  return true;
}

bool parse_int(std::string_view text, int& out) {
  text = without_plus(trim(text));
  int v = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (text.empty() || ec != std::errc() || end != text.data() + text.size()) return false;
  out = v;
  return true;
}

bool parse_ipoc(std::string_view text, std::uint64_t& out, std::string_view& digits) {
  text = trim(text);
  if (text.empty() || text.size() > 20) return false;
  for (char ch : text) {
    if (ch < '0' || ch > '9') return false;
  }
  std::uint64_t v = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || end != text.data() + text.size()) return false;
  out = v;
  digits = text;
  return true;
}

}  // namespace vpf::gateway::xml
