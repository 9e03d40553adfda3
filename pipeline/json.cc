#include "pipeline/json.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <set>
#include <sstream>
#include <vector>

namespace vpf {
namespace {

// 1-based line and column of byte offset `byte` (1-based, as nlohmann reports it).
std::string position_of(std::string_view text, size_t byte) {
  size_t line = 1, column = 1;
  for (size_t i = 0; i + 1 < byte && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return std::to_string(line) + ":" + std::to_string(column);
}

// nlohmann's what(): "[json.exception.parse_error.101] parse error at line 2, column 7:
// syntax error while parsing value - unexpected '}'; expected ...": keep what follows the
// position, which says what was wrong.
std::string description_of(const nlohmann::json::parse_error& e) {
  const std::string what = e.what();
  const auto column = what.find(", column ");
  const auto colon = column == std::string::npos ? std::string::npos : what.find(": ", column);
  return colon == std::string::npos ? what : what.substr(colon + 2);
}

// Where a value sits in its document, for messages: "runs[3].duration_s".
std::string field_path(const std::string& parent, const std::string& key) {
  return parent.empty() ? key : parent + "." + key;
}

void warn_non_finite(const Json& value, const std::string& where, std::string_view what) {
  if (value.is_number_float() && !std::isfinite(value.get<double>())) {
    std::fprintf(stderr, "vpf: warning: %.*s: %s is %s, written as null\n", static_cast<int>(what.size()), what.data(),
                 where.empty() ? "(the document)" : where.c_str(),
                 std::isnan(value.get<double>()) ? "NaN" : "infinite");
  } else if (value.is_object()) {
    for (const auto& [key, member] : value.items()) warn_non_finite(member, field_path(where, key), what);
  } else if (value.is_array()) {
    for (size_t i = 0; i < value.size(); ++i) warn_non_finite(value[i], where + "[" + std::to_string(i) + "]", what);
  }
}

}  // namespace

Json parse_json(std::string_view text, const std::string& source_name) {
  // Duplicate keys: nlohmann keeps the last; a hand-edited file with two values for one
  // key is a mistake worth naming. One set of keys per open object.
  std::vector<std::set<std::string>> keys;
  std::string duplicate;
  const Json::parser_callback_t check_keys = [&](int, Json::parse_event_t event, Json& parsed) {
    if (event == Json::parse_event_t::object_start) keys.emplace_back();
    if (event == Json::parse_event_t::object_end && !keys.empty()) keys.pop_back();
    if (event == Json::parse_event_t::key && !keys.empty() && !keys.back().insert(parsed.get<std::string>()).second &&
        duplicate.empty())
      duplicate = parsed.get<std::string>();
    return true;
  };
  Json value;
  try {
    value = Json::parse(text.begin(), text.end(), check_keys);
  } catch (const nlohmann::json::parse_error& e) {
    throw JsonError(source_name + ":" + position_of(text, e.byte) + ": " + description_of(e));
  }
  if (!duplicate.empty()) throw JsonError(source_name + ": duplicate key \"" + duplicate + "\"");
  return value;
}

Json read_json_file(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw JsonError(file + ": cannot open file");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw JsonError(file + ": read failed");
  return parse_json(text.str(), file);
}

std::string dump_json(const Json& value, int indent, std::string_view what) {
  warn_non_finite(value, "", what);
  // Invalid UTF-8 in a string (a path from the command line) is replaced, not thrown on.
  return value.dump(indent, ' ', false, Json::error_handler_t::replace);
}

}  // namespace vpf
