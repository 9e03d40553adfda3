#pragma once
// How every vpf progress line writes a duration: "12.3s", "4m05s", "1h02m". One format, so
// `vpf demo` can read back the ETAs its children print (demo_report.h eta_in_line_s).

#include <cstdio>
#include <string>

namespace vpf {

inline std::string duration_text(double s) {
  char text[32];
  if (s >= 3600)
    std::snprintf(text, sizeof text, "%dh%02dm", static_cast<int>(s / 3600), static_cast<int>(s / 60) % 60);
  else if (s >= 60)
    std::snprintf(text, sizeof text, "%dm%02ds", static_cast<int>(s / 60), static_cast<int>(s) % 60);
  else
    std::snprintf(text, sizeof text, "%.1fs", s < 0 ? 0.0 : s);
  return text;
}

}  // namespace vpf
