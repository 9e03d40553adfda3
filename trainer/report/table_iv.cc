#include "trainer/report/table_iv.h"

#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>
#include <vector>

#include "trainer/report/mann_whitney.h"
#include "trainer/report/welch_t_test.h"

namespace vpf::report {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kSignificance = 0.05;  // paper Table IV reports p < 0.05

std::string fixed(double v, int decimals) {
  if (!std::isfinite(v)) return "–";
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, v);
  return buffer;
}

std::size_t display_width(const std::string& s) {
  std::size_t width = 0;
  for (unsigned char c : s) width += (c & 0xC0) != 0x80 ? 1 : 0;  // count UTF-8 lead bytes
  return width;
}

std::string pad(const std::string& s, std::size_t width) {
  const std::size_t w = display_width(s);
  return w >= width ? s : s + std::string(width - w, ' ');
}

struct Tests {
  double mann_whitney = kNaN, welch = kNaN;
  bool exact = false;
};

Tests run_tests(const std::vector<double>& a, const std::vector<double>& b) {
  Tests t;
  if (!a.empty() && !b.empty()) {
    const MannWhitneyResult mw = mann_whitney_u(a, b);
    t.mann_whitney = mw.p_value;
    t.exact = mw.exact;
  }
  if (a.size() >= 2 && b.size() >= 2) t.welch = welch_t_test(a, b).p_value;
  return t;
}

// Decimals as in Table IV: errors to 2 decimals (mm), durations to 2 (s).
std::vector<std::string> stat_cells(const Summary& s, double p) {
  const std::string mark = std::isfinite(p) && p < kSignificance ? " *" : "";
  return {fixed(s.mean, 2) + " ± " + fixed(s.sd, 2), fixed(s.min, 2) + "–" + fixed(s.max, 2), fixed(s.median, 2),
          fixed(s.iqr, 2), format_p(p) + mark};
}

}  // namespace

std::string format_p(double p) {
  if (!std::isfinite(p)) return "n/a";
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, p < 1e-3 ? "%.2e" : "%.4f", p);
  return buffer;
}

ComparisonP compare_p_values(const EvalResult& a, const EvalResult& b) {
  const Tests error = run_tests(error_samples_mm(a), error_samples_mm(b));
  const Tests duration = run_tests(duration_samples_s(a), duration_samples_s(b));
  const Tests energy = run_tests(energy_samples_j(a), energy_samples_j(b));
  return {error.mann_whitney, duration.mann_whitney, energy.mann_whitney, error.welch,
          duration.welch,     energy.welch,          error.exact,         duration.exact};
}

std::string format_table_iv(const NamedResult& a, const NamedResult& b) {
  const EvalSummary sa = summarise(a.result), sb = summarise(b.result);
  const ComparisonP p = compare_p_values(a.result, b.result);

  const std::vector<std::string> row_names = {"mean ± SD", "min–max", "median", "IQR", "p"};
  const std::vector<std::vector<std::string>> columns = {
      stat_cells(sa.error_mm, p.error_mann_whitney), stat_cells(sa.duration_s, p.duration_mann_whitney),
      stat_cells(sb.error_mm, p.error_mann_whitney), stat_cells(sb.duration_s, p.duration_mann_whitney)};
  const std::vector<std::string> headers = {a.name + " error (mm)", a.name + " duration (s)", b.name + " error (mm)",
                                            b.name + " duration (s)"};
  std::vector<std::size_t> widths;
  for (std::size_t c = 0; c < columns.size(); ++c) {
    std::size_t w = display_width(headers[c]);
    for (const auto& cell : columns[c]) w = std::max(w, display_width(cell));
    widths.push_back(w + 2);
  }
  constexpr std::size_t kRowNameWidth = 12;

  std::ostringstream out;
  out << "Table IV: " << a.name << " (" << a.result.runs.size() << " runs) vs " << b.name << " ("
      << b.result.runs.size() << " runs)";
  if (!a.result.path.empty()) out << ", path " << a.result.path;
  if (!b.result.path.empty() && b.result.path != a.result.path) out << " / " << b.result.path;
  out << "\n";
  auto emit_row = [&](const std::string& name, auto cell) {
    std::string line = pad(name, kRowNameWidth);
    for (std::size_t c = 0; c < columns.size(); ++c) line += pad(cell(c), widths[c]);
    line.erase(line.find_last_not_of(' ') + 1);  // no trailing blanks
    out << line << "\n";
  };
  emit_row("", [&](std::size_t c) { return headers[c]; });
  for (std::size_t r = 0; r < row_names.size(); ++r)
    emit_row(row_names[r], [&](std::size_t c) { return columns[c][r]; });

  auto completed = [](const EvalResult& r, double rate) {
    const auto done = static_cast<std::size_t>(std::lround(rate * static_cast<double>(r.runs.size())));
    return std::to_string(std::isfinite(rate) ? done : 0) + "/" + std::to_string(r.runs.size()) + " (" +
           fixed(100.0 * rate, 0) + " %)";
  };
  out << "\ncompleted   " << pad(a.name + ": " + completed(a.result, sa.completion_rate), 30) << b.name << ": "
      << completed(b.result, sb.completion_rate) << "\n";
  out << "energy (J)  " << pad(a.name + ": " + fixed(sa.energy_j.mean, 1) + " ± " + fixed(sa.energy_j.sd, 1), 30)
      << b.name << ": " << fixed(sb.energy_j.mean, 1) << " ± " << fixed(sb.energy_j.sd, 1)
      << "   p = " << format_p(p.energy_mann_whitney) << "\n";

  out << "\np: two-sided Mann-Whitney U (" << (p.error_exact ? "exact" : "normal approx.") << " for error, "
      << (p.duration_exact ? "exact" : "normal approx.") << " for duration); * p < 0.05\n"
      << "Welch's t-test: error p = " << format_p(p.error_welch) << ", duration p = " << format_p(p.duration_welch)
      << ", energy p = " << format_p(p.energy_welch) << "\n"
      << "error over all runs; duration and energy over completed runs only; "
         "SD with n-1; median and IQR by linear interpolation (R type 7)\n";
  return out.str();
}

}  // namespace vpf::report
