#include "trainer/report/csv_plot.h"

#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <stdexcept>

namespace vpf::report {
namespace {

std::string trim(const std::string& s) {
  const auto first = s.find_first_not_of(" \t\r");
  if (first == std::string::npos) return "";
  return s.substr(first, s.find_last_not_of(" \t\r") - first + 1);
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> cells;
  std::size_t start = 0;
  for (;;) {
    const auto comma = line.find(',', start);
    cells.push_back(trim(line.substr(start, comma == std::string::npos ? std::string::npos : comma - start)));
    if (comma == std::string::npos) return cells;
    start = comma + 1;
  }
}

}  // namespace

const std::vector<double>& CsvColumns::column(const std::string& name, const std::string& file) const {
  for (std::size_t c = 0; c < names.size(); ++c)
    if (names[c] == name) return values[c];
  std::string known;
  for (const auto& n : names) known += (known.empty() ? "" : ", ") + n;
  throw std::runtime_error(file + ": no column '" + name + "' (columns: " + known + ")");
}

CsvColumns read_csv_columns(const std::string& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error(file + ": cannot open file");
  CsvColumns out;
  std::string line;
  int line_number = 0;
  while (std::getline(in, line)) {
    ++line_number;
    const std::string t = trim(line);
    if (t.empty() || t[0] == '#') continue;
    const std::vector<std::string> cells = split(t);
    if (out.names.empty()) {
      out.names = cells;
      out.values.resize(cells.size());
      continue;
    }
    if (cells.size() != out.names.size())
      throw std::runtime_error(file + ":" + std::to_string(line_number) + ": " + std::to_string(cells.size()) +
                               " cells, the header has " + std::to_string(out.names.size()));
    for (std::size_t c = 0; c < cells.size(); ++c) {
      double v = std::numeric_limits<double>::quiet_NaN();
      const std::string& cell = cells[c];
      if (!cell.empty() && cell != "nan" && cell != "NaN") {
        const auto result = std::from_chars(cell.data(), cell.data() + cell.size(), v);
        if (result.ec != std::errc() || result.ptr != cell.data() + cell.size())
          throw std::runtime_error(file + ":" + std::to_string(line_number) + ": column '" + out.names[c] + "': '" +
                                   cell + "' is not a number");
      }
      out.values[c].push_back(v);
    }
  }
  if (out.names.empty()) throw std::runtime_error(file + ": no header line");
  return out;
}

void plot_csv_columns(const std::string& csv_file, const std::string& x_column,
                      const std::vector<std::string>& y_columns, const std::string& png_file, const std::string& title,
                      const std::string& y_label, PlotOptions options) {
  const CsvColumns csv = read_csv_columns(csv_file);
  Plot plot(title, x_column, y_label, options);
  const std::vector<double>& x = csv.column(x_column, csv_file);
  for (const std::string& name : y_columns) plot.add_line(name, x, csv.column(name, csv_file));
  plot.save_png(png_file);
}

}  // namespace vpf::report
