#include "sim_publisher/env/pose_history.h"

#include <stdexcept>

namespace vpf::sim {

PlanarPose interpolate(const PlanarPose& a, const PlanarPose& b, double w) {
  return {a.x_m + (b.x_m - a.x_m) * w, a.y_m + (b.y_m - a.y_m) * w, a.yaw_rad + (b.yaw_rad - a.yaw_rad) * w};
}

void PoseHistory::reset(double t_s, const PlanarPose& pose) {
  poses_.clear();
  poses_.push_back({t_s, pose});
}

void PoseHistory::push(double t_s, const PlanarPose& pose) {
  if (!poses_.empty() && !(t_s > poses_.back().t_s)) throw std::logic_error("PoseHistory::push: time must increase");
  poses_.push_back({t_s, pose});
  // Keep one pose at or before newest - span, so at() still interpolates across it.
  while (poses_.size() > 2 && poses_[1].t_s <= t_s - span_s_) poses_.pop_front();
}

PlanarPose PoseHistory::at(double t_s) const {
  if (poses_.empty()) throw std::logic_error("PoseHistory::at: empty history (reset first)");
  if (t_s <= poses_.front().t_s) return poses_.front().pose;
  if (t_s >= poses_.back().t_s) return poses_.back().pose;
  size_t i = poses_.size() - 1;  // recent times are asked most: search from the newest
  while (poses_[i - 1].t_s > t_s) --i;
  const Timed& a = poses_[i - 1];
  const Timed& b = poses_[i];
  return interpolate(a.pose, b.pose, (t_s - a.t_s) / (b.t_s - a.t_s));
}

}  // namespace vpf::sim
