#include "task/path/path_io.h"

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string_view>
#include <vector>

#include "task/path/path_smoothing.h"

namespace vpf::task {

namespace {

constexpr std::string_view kHeader = "x_m,y_m";
constexpr std::string_view kColumnNames[2] = {"x_m", "y_m"};
constexpr std::string_view kUtf8Bom = "\xEF\xBB\xBF";

struct ParsedCsv {
  Path path;
  std::vector<std::size_t> lines;  // 1-based source line of each waypoint
  std::size_t last_line = 0;       // last line that held the header or a waypoint
};

std::string_view trim(std::string_view s) {
  const auto first = s.find_first_not_of(" \t\r\v\f");
  if (first == std::string_view::npos) return {};
  const auto last = s.find_last_not_of(" \t\r\v\f");
  return s.substr(first, last - first + 1);
}

std::vector<std::string_view> split_fields(std::string_view line) {
  std::vector<std::string_view> fields;
  std::size_t start = 0;
  while (true) {
    const auto comma = line.find(',', start);
    fields.push_back(trim(line.substr(start, comma - start)));
    if (comma == std::string_view::npos) return fields;
    start = comma + 1;
  }
}

std::string read_whole_file(const std::string& file) {
  std::error_code ec;
  if (std::filesystem::is_directory(file, ec)) {
    throw PathError(file + ": cannot read path file: it is a directory");
  }
  std::ifstream in(file, std::ios::binary);
  if (!in) throw PathError(file + ": cannot open path file: " + std::strerror(errno));
  std::ostringstream content;
  content << in.rdbuf();
  if (in.bad()) throw PathError(file + ": cannot read path file: " + std::strerror(errno));
  return std::move(content).str();
}

// One value; `where` is "FILE:LINE: " for the message.
double parse_value(std::string_view field, std::string_view column, const std::string& where) {
  if (field.empty()) throw PathError(where + "empty value in column " + std::string(column));
  std::string_view digits = field;
  if (digits.front() == '+') digits.remove_prefix(1);  // from_chars rejects a leading '+'
  double value = 0.0;
  const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
  if (error == std::errc::result_out_of_range) {
    throw PathError(where + "value '" + std::string(field) + "' in column " + std::string(column) + " is out of range");
  }
  if (error != std::errc() || end != digits.data() + digits.size()) {
    throw PathError(where + "value '" + std::string(field) + "' in column " + std::string(column) + " is not a number");
  }
  if (!std::isfinite(value)) {
    throw PathError(where + "value '" + std::string(field) + "' in column " + std::string(column) +
                    " is not a finite number");
  }
  return value;
}

// Syntax only: header, columns, numbers. The geometry is validate_path's job.
ParsedCsv parse_csv(const std::string& file) {
  const std::string content = read_whole_file(file);
  std::string_view rest = content;
  if (rest.substr(0, kUtf8Bom.size()) == kUtf8Bom) rest.remove_prefix(kUtf8Bom.size());

  ParsedCsv parsed;
  parsed.path.name = file;
  bool header_seen = false;
  std::size_t line_number = 0;
  while (!rest.empty()) {
    const auto newline = rest.find('\n');
    const std::string_view line = trim(rest.substr(0, newline));
    rest = newline == std::string_view::npos ? std::string_view{} : rest.substr(newline + 1);
    ++line_number;
    if (line.empty() || line.front() == '#') continue;

    const std::string where = file + ":" + std::to_string(line_number) + ": ";
    const std::vector<std::string_view> fields = split_fields(line);
    if (!header_seen) {
      if (fields.size() != 2 || fields[0] != kColumnNames[0] || fields[1] != kColumnNames[1]) {
        throw PathError(where + "header is '" + std::string(line) + "', expected '" + std::string(kHeader) + "'");
      }
      header_seen = true;
      parsed.last_line = line_number;
      continue;
    }
    if (fields.size() != 2) {
      throw PathError(where + "expected 2 values (" + std::string(kHeader) + "), found " +
                      std::to_string(fields.size()) + " in '" + std::string(line) + "'");
    }
    parsed.path.waypoints_m.emplace_back(parse_value(fields[0], kColumnNames[0], where),
                                         parse_value(fields[1], kColumnNames[1], where));
    parsed.lines.push_back(line_number);
    parsed.last_line = line_number;
  }
  if (!header_seen) {
    throw PathError(file + ":1: file is empty; expected the header '" + std::string(kHeader) +
                    "' and one waypoint per line");
  }
  return parsed;
}

void check_count(const ParsedCsv& parsed, const PathLimits& limits) {
  const std::size_t count = parsed.path.waypoints_m.size();
  if (count < limits.min_waypoints) {
    throw PathError(parsed.path.name + ":" + std::to_string(parsed.last_line) + ": path has " + std::to_string(count) +
                    " waypoint(s), needs at least " + std::to_string(limits.min_waypoints));
  }
}

}  // namespace

Path load_path_csv(const std::string& file, const PathLimits& limits) {
  ParsedCsv parsed = parse_csv(file);
  check_count(parsed, limits);
  validate_path(parsed.path, limits, file, parsed.lines);
  return std::move(parsed.path);
}

Path load_path_csv(const std::string& file, const PathLimits& limits, double resample_spacing_m) {
  if (!(resample_spacing_m > 0.0)) {
    throw std::invalid_argument("load_path_csv: resample_spacing_m must be > 0");
  }
  ParsedCsv parsed = parse_csv(file);
  check_count(parsed, limits);
  // The file's own points: everything but the upper spacing limit, with line numbers.
  PathLimits relaxed = limits;
  relaxed.max_spacing_m = std::numeric_limits<double>::infinity();
  validate_path(parsed.path, relaxed, file, parsed.lines);
  Path resampled = resample_path(parsed.path, resample_spacing_m);
  validate_path(resampled, limits, file + " (resampled)");
  return resampled;
}

void save_path_csv(const Path& path, const std::string& file) {
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  if (!out) throw PathError(file + ": cannot write path file: " + std::strerror(errno));
  std::string name = path.name;
  for (char& c : name) {
    if (c == '\n' || c == '\r') c = ' ';  // keep the comment on one line
  }
  out << "# vpf path '" << name << "', " << path.waypoints_m.size()
      << " waypoints, workbench frame (m), travel order for direction +x\n"
      << kHeader << '\n';
  char buffer[64];
  for (const Eigen::Vector2d& p : path.waypoints_m) {
    // std::to_chars writes the shortest text that reads back as the very same double
    // (like %.17g, but 0.1 stays "0.1"), independent of the locale.
    char* end = std::to_chars(buffer, buffer + 30, p.x()).ptr;
    *end++ = ',';
    end = std::to_chars(end, end + 30, p.y()).ptr;
    *end++ = '\n';
    out.write(buffer, end - buffer);
  }
  out.close();
  if (!out) throw PathError(file + ": cannot write path file: " + std::strerror(errno));
}

}  // namespace vpf::task
