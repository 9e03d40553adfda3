#pragma once
// A small line / scatter plot drawn with OpenCV into a PNG: the figures of the paper
// (loss curves, rewards, trajectories, errors, axis power) without a plotting library.
// Axes with nice ticks and labels, a title, axis labels (put the unit in them:
// "error (mm)"), several series with a legend, optional logarithmic y axis and equal
// aspect (one metre is as long in x as in y: for trajectories on the workbench).
//
// Non-finite points are skipped; a line is broken there. With log y, values <= 0 are
// skipped too. A plot without any plottable point still renders its frame and title.

#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace vpf::report {

enum class SeriesStyle { line, scatter };

struct Series {
  std::string label;  // empty: not in the legend
  std::vector<double> x, y;
  SeriesStyle style = SeriesStyle::line;
  std::optional<cv::Scalar> colour_bgr;  // default: the next colour of the palette
  int thickness_px = 2;                  // line width, or marker radius for scatter
};

struct PlotOptions {
  int width_px = 900, height_px = 600;
  bool log_y = false;
  bool equal_aspect = false;
};

class Plot {
 public:
  Plot(std::string title, std::string x_label, std::string y_label, PlotOptions options = {});

  // x and y must have the same length (std::invalid_argument otherwise).
  Plot& add(Series series);
  Plot& add_line(const std::string& label, std::vector<double> x, std::vector<double> y);
  Plot& add_scatter(const std::string& label, std::vector<double> x, std::vector<double> y);

  cv::Mat render() const;  // CV_8UC3, BGR
  // Throws std::runtime_error naming `file` when it cannot be written.
  void save_png(const std::string& file) const;

  const std::vector<Series>& series() const { return series_; }

 private:
  struct Frame;  // the data-to-pixel mapping of one render
  Frame frame() const;

  std::string title_, x_label_, y_label_;
  PlotOptions options_;
  std::vector<Series> series_;
};

}  // namespace vpf::report
