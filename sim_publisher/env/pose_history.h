#pragma once
// A short history of measured TCP poses (one per RSI cycle), so the camera can show where
// the TCP was a delay earlier and blur over an exposure (realism.h).
//
// Contract: reset(t, pose) starts the history with the TCP at rest on pose (also before t);
// push() appends strictly later poses; at(t) interpolates linearly between the two poses
// around t (yaw too: yaws are continuous, never wrapped), holds the oldest pose before it
// and the newest after it. Poses older than span_s before the newest are dropped.

#include <deque>

#include "sim_publisher/env/tcp_motion.h"

namespace vpf::sim {

class PoseHistory {
 public:
  explicit PoseHistory(double span_s = 0.5) : span_s_(span_s) {}

  void reset(double t_s, const PlanarPose& pose);
  void push(double t_s, const PlanarPose& pose);  // throws std::logic_error unless t_s > the newest
  PlanarPose at(double t_s) const;
  size_t size() const { return poses_.size(); }

 private:
  struct Timed {
    double t_s;
    PlanarPose pose;
  };
  double span_s_;
  std::deque<Timed> poses_;
};

// a + (b - a) * w for every field.
PlanarPose interpolate(const PlanarPose& a, const PlanarPose& b, double w);

}  // namespace vpf::sim
