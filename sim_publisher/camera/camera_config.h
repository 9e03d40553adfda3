#pragma once
// The TCP camera's settings and the geometry that ties its image to the workbench.
//
// The camera sits at the TCP and looks straight down (optical axis = −z). Its pose on the
// workbench is (x_m, y_m, yaw_rad): (x_m, y_m) is the workbench point at the image centre,
// and yaw_rad is the heading of the IMAGE-UP direction in the workbench frame:
//   image up    = ( cos yaw,  sin yaw)
//   image right = ( sin yaw, −cos yaw)
// so yaw = π/2 gives image up = +y and image right = +x: the image is the bench seen from
// above, not mirrored (the paper-style fixed orientation). A camera that turns to face the
// direction of travel (paper §1 "Which way is forward?") uses yaw = heading of travel, so
// "forward" is always image-up.
//
// Image pixels: row 0 at the top, RGB byte order, row-major, resolution² × 3 bytes.
// Pixel coordinates (col, row) below use OpenCV's pixel-centre convention: pixel (c, r)
// covers [c−0.5, c+0.5] × [r−0.5, r+0.5], so the image centre is ((N−1)/2, (N−1)/2) =
// (31.5, 31.5) for N = 64.

#include <Eigen/Core>

#include "task/camera_frame.h"  // image_up, image_right: the convention above

namespace vpf::sim {

struct CameraConfig {
  // Side of the square the camera sees on the workbench. For a pinhole camera at height h
  // above the bench with (full) field of view fov: footprint = 2·h·tan(fov/2), see
  // footprint_for(). [ours]: the paper gives neither; the feasibility probe used 96 mm,
  // i.e. 1.5 mm/px at 64 px, which shows an 8 mm line as ≈ 5 px with room to see curves.
  double footprint_m = 0.096;
  int resolution_px = 64;        // the image is resolution_px × resolution_px (paper: 64)
  double brightness_gain = 1.0;  // every channel × gain, saturated at 255 (exposure / lighting)
  double noise_sd = 0.0;         // Gaussian sensor noise per pixel and channel, 0–255 units
  // Anti-aliasing: the bench is sampled supersample × supersample times per pixel and
  // box-averaged. 1 = one bilinear sample per pixel from a texture pre-shrunk to the
  // camera's own scale (≈ 3× faster, a little blurrier).
  int supersample = 2;
};

// Footprint of a downward camera at height_m above the bench with field of view fov_rad
// (across the square image): 2·h·tan(fov/2). E.g. 0.2 m and 27° → 0.096 m.
// Throws std::invalid_argument unless height_m > 0 and 0 < fov_rad < π.
double footprint_for(double height_m, double fov_rad);

// Where workbench point `point_m` appears in the image of a camera at (x_m, y_m, yaw_rad),
// as (col, row) in the pixel-centre convention; may lie outside [−0.5, N−0.5].
Eigen::Vector2d workbench_to_image_px(const Eigen::Vector2d& point_m, double x_m, double y_m, double yaw_rad,
                                      const CameraConfig& config);

// The inverse: the workbench point seen at image position `pixel` (col, row).
Eigen::Vector2d image_px_to_workbench(const Eigen::Vector2d& pixel, double x_m, double y_m, double yaw_rad,
                                      const CameraConfig& config);

}  // namespace vpf::sim
