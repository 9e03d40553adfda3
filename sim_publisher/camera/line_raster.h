#pragma once
// Anti-aliased painting of a thick polyline into an 8-bit RGB image, used to draw paths on
// the workbench texture.
//
// Why not cv::polylines: its thickness is a whole number of pixels, so a 4.5 mm line at
// 1 px/mm could not be drawn and widths would be quantised. Here each pixel's coverage is
// computed from the distance d of its centre to the polyline (the union of capsules of
// radius w/2 around the segments): coverage = clamp(w/2 − d + 0.5, 0, 1), the area of a
// unit pixel inside a straight edge. Caps and joins are therefore round, and the painted
// width summed across a straight line equals w exactly.

#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

namespace vpf::sim {

// Blends `colour` over `rgb` (CV_8UC3) along the polyline through `points_px`
// ((col, row), pixel-centre convention) with stroke width `width_px`:
// pixel = pixel + (colour − pixel) · coverage. Parts outside the image are clipped.
// One point paints a round dot; no points paint nothing.
void paint_polyline(cv::Mat& rgb, const std::vector<Eigen::Vector2d>& points_px, double width_px,
                    const cv::Vec3b& colour);

}  // namespace vpf::sim
