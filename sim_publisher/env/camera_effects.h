#pragma once
// The camera side of a realism profile (realism.h) as pure functions: where the camera sits
// given the TCP (mount error), when within an exposure it samples the scene (motion blur),
// how bright the scene is at a time (lighting drift), and the per-episode draws of both.
// The reward and the distance to the path stay the TCP's; only the image uses these.

#include <random>
#include <vector>

#include "sim_publisher/camera/camera_config.h"
#include "sim_publisher/env/realism.h"
#include "sim_publisher/env/tcp_motion.h"

namespace vpf::sim {

struct CameraMount {  // the camera relative to the TCP, tool frame (x = image right, y = image up)
  double x_m = 0, y_m = 0, yaw_rad = 0;
};

// The camera pose on the workbench for a TCP pose: offset turned with the TCP, yaw added.
PlanarPose camera_pose(const PlanarPose& tcp, const CameraMount& mount);

// The profile's mount plus this episode's jitter (uniform +-mount_jitter_m per axis,
// +-mount_jitter_rad); draws three numbers from rng whatever the jitter.
CameraMount draw_mount(const RealismProfile& profile, std::mt19937& rng);

struct Lighting {  // gain(t) = base x (1 + drift sin(2 pi t / period + phase))
  double base_gain = 1, drift = 0, period_s = 20, phase_rad = 0;
  double gain_at(double t_s) const;
  // The range gain_at() stays in: base x (1 -+ drift).
  double min_gain() const { return base_gain * (1 - drift); }
  double max_gain() const { return base_gain * (1 + drift); }
};

// base_gain x (1 + u), u uniform in +-light_jitter, phase uniform in [0, 2 pi): two draws.
Lighting draw_lighting(const RealismProfile& profile, double base_gain, std::mt19937& rng);

// The camera a profile's cell really has: its footprint camera_scale_error larger (the camera
// sits higher or lower above the bench than measured), the rest as configured.
CameraConfig with_scale_error(const CameraConfig& camera, const RealismProfile& profile);

// What the camera does to one step's image (realism.h): its age delay_s +- the jitter, a lost
// frame (the image comes a frame period later) and a repeated one (a frame period older).
struct FrameTiming {
  double delay_s = 0;  // from the image to the action that answers it
  double wait_s = 0;   // extra time before the image (a lost frame)
  double older_s = 0;  // the image shows the arm this much earlier (a repeated frame)
};
// Three draws from rng whatever the profile, so one episode's stream stays fixed.
FrameTiming draw_frame_timing(const RealismProfile& profile, std::mt19937& rng);

// samples times spread evenly over [t_mid - exposure/2, t_mid + exposure/2] (cell centres);
// one sample (t_mid) when samples <= 1 or exposure_s <= 0.
std::vector<double> exposure_times(double t_mid_s, double exposure_s, int samples);

// How far (pixels) any image point moves between camera poses a and b: the centre shift
// plus the rotation's arc at the image corner.
double motion_px(const PlanarPose& a, const PlanarPose& b, const CameraConfig& camera);

}  // namespace vpf::sim
