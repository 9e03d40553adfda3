#pragma once
// The workbench the TCP camera looks at: an RGB picture of the bench surface plus the
// scale and origin that place it in the workbench frame.
//
// Workbench frame (shared by the whole project): metres, origin at the workbench centre,
// x right, y up (seen from above), surface at z = 0.
//
// Texture pixel coordinates follow OpenCV: (col, row), row 0 at the top, and the integer
// coordinate (c, r) is the CENTRE of pixel (c, r) — pixel (c, r) covers [c-0.5, c+0.5] ×
// [r-0.5, r+0.5]. Rows grow downwards while y grows upwards, so the texture is the bench
// seen from above, not mirrored.

#include <optional>
#include <string>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "task/path/path.h"

namespace vpf::sim {

struct WorkbenchTexture {
  cv::Mat rgb;                          // CV_8UC3, bytes in R,G,B order (not OpenCV's usual BGR)
  double pixels_per_m = 1000.0;         // same scale along x and y (square texels)
  Eigen::Vector2d origin_px{0.0, 0.0};  // (col, row) of workbench point (0, 0)
  // Colour seen beyond the texture's edges. Empty: the edge pixels are repeated, which
  // suits photographs whose surroundings are unknown.
  std::optional<cv::Vec3b> outside_rgb;

  // Texture pixel coordinates (col, row) of a workbench point.
  Eigen::Vector2d to_pixel(const Eigen::Vector2d& point_m) const {
    return {origin_px.x() + pixels_per_m * point_m.x(), origin_px.y() - pixels_per_m * point_m.y()};
  }
};

struct WorkbenchStyle {
  // paper §2: background gray #8C99AA, path dark red #782829 (as R, G, B bytes).
  cv::Vec3b background_rgb{0x8C, 0x99, 0xAA};
  cv::Vec3b line_rgb{0x78, 0x28, 0x29};
  double line_width_m = 0.008;   // [ours]: the paper gives no thickness; 8 mm = 5.3 px at 1.5 mm/px
  double pixels_per_m = 1000.0;  // 1 px/mm: finer than the camera's 1.5 mm/px, so no detail is lost
  // Area drawn, centred on the workbench origin: a margin beyond the 1.0 × 0.84 m reachable
  // area so that the camera (96 mm footprint) never sees the texture's edge.
  double width_m = 1.2;
  double height_m = 1.04;
};

// Draws `path` as an anti-aliased polyline with round caps and joins on a uniform
// background. Width and position are exact to sub-pixel precision (the coverage of each
// texel is computed from its distance to the polyline, not from integer-thickness strokes).
// An empty path gives a bare bench. Throws std::invalid_argument for a non-positive size,
// scale or line width.
WorkbenchTexture draw_workbench(const task::Path& path, const WorkbenchStyle& style);

// A photograph (or any image file OpenCV reads) of a real workbench, e.g. the paper's test
// texture. `pixels_per_m` is the photo's scale and `origin_px` the (col, row) of workbench
// point (0, 0) in it. Beyond its edges the camera sees the edge pixels repeated.
// Throws std::runtime_error naming `file` if it is missing, unreadable or empty, and
// std::invalid_argument for a non-positive scale.
WorkbenchTexture load_workbench_image(const std::string& file, double pixels_per_m, Eigen::Vector2d origin_px);

}  // namespace vpf::sim
