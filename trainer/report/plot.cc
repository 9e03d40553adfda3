#include "trainer/report/plot.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "trainer/report/plot_ticks.h"

namespace vpf::report {
namespace {

// Matplotlib's "tab10" palette, as BGR: distinguishable, also in greyscale print.
const cv::Scalar kPalette[] = {{180, 119, 31}, {14, 127, 255},  {44, 160, 44},   {40, 39, 214},  {189, 103, 148},
                               {75, 86, 140},  {194, 119, 227}, {127, 127, 127}, {34, 189, 188}, {207, 190, 23}};
const cv::Scalar kBlack{0, 0, 0}, kGrid{225, 225, 225}, kWhite{255, 255, 255};
constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;
constexpr int kLeft = 90, kRight = 25, kTop = 50, kBottom = 65;  // margins for labels, px

struct Range {
  double lo = std::numeric_limits<double>::infinity(), hi = -std::numeric_limits<double>::infinity();
  void add(double v) { lo = std::min(lo, v), hi = std::max(hi, v); }
  bool empty() const { return lo > hi; }
};

void text(cv::Mat& img, const std::string& s, cv::Point at, double scale, int align_x = 0, int align_y = 0) {
  int baseline = 0;
  const cv::Size size = cv::getTextSize(s, kFont, scale, 1, &baseline);
  // align: -1 left/top, 0 centre, +1 right/bottom of `at`.
  at.x -= align_x == 0 ? size.width / 2 : align_x > 0 ? size.width : 0;
  at.y += align_y == 0 ? size.height / 2 : align_y < 0 ? size.height : 0;
  cv::putText(img, s, at, kFont, scale, kBlack, 1, cv::LINE_AA);
}

}  // namespace

struct Plot::Frame {
  Ticks x, y;
  cv::Rect area;  // plot area in pixels
  bool log_y = false;
  double map_y_value(double v) const { return log_y ? std::log10(v) : v; }
  cv::Point2d to_px(double vx, double vy) const {  // relative to `area`'s corner
    const double ylo = map_y_value(y.lo), yhi = map_y_value(y.hi);
    return {(vx - x.lo) / (x.hi - x.lo) * area.width, (yhi - map_y_value(vy)) / (yhi - ylo) * area.height};
  }
};

Plot::Plot(std::string title, std::string x_label, std::string y_label, PlotOptions options)
    : title_(std::move(title)), x_label_(std::move(x_label)), y_label_(std::move(y_label)), options_(options) {
  if (options_.width_px < 200 || options_.height_px < 150)
    throw std::invalid_argument("Plot: size must be at least 200 x 150 px");
}

Plot& Plot::add(Series series) {
  if (series.x.size() != series.y.size())
    throw std::invalid_argument("Plot '" + title_ + "': series '" + series.label + "' has " +
                                std::to_string(series.x.size()) + " x values but " + std::to_string(series.y.size()) +
                                " y values");
  if (!series.colour_bgr) series.colour_bgr = kPalette[series_.size() % std::size(kPalette)];
  series_.push_back(std::move(series));
  return *this;
}

Plot& Plot::add_line(const std::string& label, std::vector<double> x, std::vector<double> y) {
  return add(Series{label, std::move(x), std::move(y), SeriesStyle::line, std::nullopt, 2});
}

Plot& Plot::add_scatter(const std::string& label, std::vector<double> x, std::vector<double> y) {
  return add(Series{label, std::move(x), std::move(y), SeriesStyle::scatter, std::nullopt, 3});
}

Plot::Frame Plot::frame() const {
  Frame f;
  f.log_y = options_.log_y;
  f.area = cv::Rect(kLeft, kTop, options_.width_px - kLeft - kRight, options_.height_px - kTop - kBottom);
  Range rx, ry;
  for (const Series& s : series_)
    for (std::size_t i = 0; i < s.x.size(); ++i)
      if (std::isfinite(s.x[i]) && std::isfinite(s.y[i]) && (!f.log_y || s.y[i] > 0)) {
        rx.add(s.x[i]);
        ry.add(s.y[i]);
      }
  if (rx.empty()) rx = {0, 1}, ry = {f.log_y ? 0.1 : 0, 1};
  if (options_.equal_aspect && !f.log_y) {
    // Widen the narrower range so that a metre spans the same pixels on both axes.
    const double span_x = std::max(rx.hi - rx.lo, 1e-9), span_y = std::max(ry.hi - ry.lo, 1e-9);
    const double px_per_unit = std::min(f.area.width / span_x, f.area.height / span_y) * 0.9;
    const double cx = (rx.lo + rx.hi) / 2, cy = (ry.lo + ry.hi) / 2;
    const double half_x = f.area.width / px_per_unit / 2, half_y = f.area.height / px_per_unit / 2;
    f.x = nice_ticks(cx - half_x, cx + half_x, 8);
    f.y = nice_ticks(cy - half_y, cy + half_y, 6);
    // Keep the exact ranges (not widened to whole steps), else the aspect would change.
    f.x.lo = cx - half_x, f.x.hi = cx + half_x, f.y.lo = cy - half_y, f.y.hi = cy + half_y;
    std::erase_if(f.x.values, [&](double v) { return v < f.x.lo || v > f.x.hi; });
    std::erase_if(f.y.values, [&](double v) { return v < f.y.lo || v > f.y.hi; });
    return f;
  }
  f.x = nice_ticks(rx.lo, rx.hi, 8);
  f.y = f.log_y ? log_ticks(ry.lo, ry.hi) : nice_ticks(ry.lo, ry.hi, 6);
  return f;
}

cv::Mat Plot::render() const {
  cv::Mat img(options_.height_px, options_.width_px, CV_8UC3, kWhite);
  const Frame f = frame();
  const cv::Rect& a = f.area;

  // Grid and tick labels.
  for (double v : f.x.values) {
    const int px = a.x + static_cast<int>(std::lround(f.to_px(v, f.y.lo).x));
    cv::line(img, {px, a.y}, {px, a.y + a.height}, kGrid, 1);
    text(img, tick_label(v, f.x.step), {px, a.y + a.height + 8}, 0.45, 0, -1);
  }
  for (double v : f.y.values) {
    const int py = a.y + static_cast<int>(std::lround(f.to_px(f.x.lo, v).y));
    cv::line(img, {a.x, py}, {a.x + a.width, py}, kGrid, 1);
    text(img, tick_label(v, f.log_y ? 0 : f.y.step), {a.x - 6, py}, 0.45, 1, 0);
  }

  // Series, drawn into the plot area only (OpenCV clips to the sub-image).
  cv::Mat area = img(a);
  constexpr int kShift = 4;  // sub-pixel coordinates: 4 fractional bits
  auto fixed_point = [&](double vx, double vy) {
    const cv::Point2d p = f.to_px(vx, vy);
    return cv::Point(static_cast<int>(std::lround(p.x * (1 << kShift))),
                     static_cast<int>(std::lround(p.y * (1 << kShift))));
  };
  for (const Series& s : series_) {
    const cv::Scalar colour = *s.colour_bgr;
    bool have_previous = false;
    cv::Point previous;
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      const bool ok = std::isfinite(s.x[i]) && std::isfinite(s.y[i]) && (!f.log_y || s.y[i] > 0);
      if (!ok) {
        have_previous = false;  // a gap in the data is a gap in the line
        continue;
      }
      const cv::Point p = fixed_point(s.x[i], s.y[i]);
      if (s.style == SeriesStyle::scatter) {
        cv::circle(area, p, s.thickness_px << kShift, colour, cv::FILLED, cv::LINE_AA, kShift);
      } else if (have_previous) {
        cv::line(area, previous, p, colour, s.thickness_px, cv::LINE_AA, kShift);
      }
      previous = p;
      have_previous = true;
    }
  }
  cv::rectangle(img, a, kBlack, 1);

  // Title, axis labels (the y label is drawn rotated: render it flat, then turn it).
  text(img, title_, {options_.width_px / 2, 22}, 0.65, 0, 0);
  text(img, x_label_, {a.x + a.width / 2, options_.height_px - 18}, 0.55, 0, 0);
  if (!y_label_.empty()) {
    int baseline = 0;
    const cv::Size size = cv::getTextSize(y_label_, kFont, 0.55, 1, &baseline);
    cv::Mat label(size.height + baseline + 4, size.width + 4, CV_8UC3, kWhite);
    cv::putText(label, y_label_, {2, size.height + 2}, kFont, 0.55, kBlack, 1, cv::LINE_AA);
    cv::Mat turned;
    cv::rotate(label, turned, cv::ROTATE_90_COUNTERCLOCKWISE);
    const int x0 = 8, y0 = std::max(0, a.y + a.height / 2 - turned.rows / 2);
    if (x0 + turned.cols <= img.cols && y0 + turned.rows <= img.rows)
      turned.copyTo(img(cv::Rect(x0, y0, turned.cols, turned.rows)));
  }

  // Legend, top right inside the plot area.
  int row = 0;
  for (const Series& s : series_) {
    if (s.label.empty()) continue;
    int baseline = 0;
    const cv::Size size = cv::getTextSize(s.label, kFont, 0.45, 1, &baseline);
    const int y = a.y + 16 + 20 * row++;
    const int x_text = a.x + a.width - 12 - size.width;
    cv::rectangle(img, {x_text - 34, y - 12}, {a.x + a.width - 6, y + 7}, kWhite, cv::FILLED);
    if (s.style == SeriesStyle::scatter)
      cv::circle(img, {x_text - 17, y - 3}, 4, *s.colour_bgr, cv::FILLED, cv::LINE_AA);
    else
      cv::line(img, {x_text - 28, y - 3}, {x_text - 6, y - 3}, *s.colour_bgr, 2, cv::LINE_AA);
    cv::putText(img, s.label, {x_text, y + 2}, kFont, 0.45, kBlack, 1, cv::LINE_AA);
  }
  return img;
}

void Plot::save_png(const std::string& file) const {
  bool written = false;
  try {
    written = cv::imwrite(file, render());
  } catch (const cv::Exception&) {
    written = false;  // e.g. an unknown extension: report it like any write failure
  }
  if (!written)
    throw std::runtime_error("cannot write plot '" + file + "' (missing folder, no permission, or not .png)");
}

}  // namespace vpf::report
