#pragma once
// JSON for every file and --json output of vpf, on nlohmann-json. Objects keep their keys
// in insertion order (ordered_json), so a written file reads in the order its writer chose
// and diffs stay small. Reading is strict: one value, no comments, no trailing commas, no
// NaN, no duplicate keys; every error names the source and where.

#include <stdexcept>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

namespace vpf {

using Json = nlohmann::ordered_json;

// Bad JSON text, or a document without the expected shape. The message names the file
// and where: "FILE:LINE:COL: ..." for syntax, "FILE: runs[3].duration_s: ..." for shape.
class JsonError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

Json parse_json(std::string_view text, const std::string& source_name);
// Reads and parses a whole file; a missing or unreadable file throws JsonError naming it.
Json read_json_file(const std::string& file);

// JSON text of `value`: compact when indent < 0, else `indent` spaces per level. JSON has
// no NaN or infinity: such numbers are written as null, and each one is named on stderr
// once ("vpf: warning: WHAT: summary.mean_mm is NaN, written as null").
std::string dump_json(const Json& value, int indent, std::string_view what);

}  // namespace vpf
