#include "sim_publisher/env/camera_effects.h"

#include <algorithm>

#include <cmath>

namespace vpf::sim {

PlanarPose camera_pose(const PlanarPose& tcp, const CameraMount& mount) {
  const Eigen::Vector2d offset_m = task::camera_to_workbench({mount.x_m, mount.y_m}, tcp.yaw_rad);
  return {tcp.x_m + offset_m.x(), tcp.y_m + offset_m.y(), tcp.yaw_rad + mount.yaw_rad};
}

CameraConfig with_scale_error(const CameraConfig& camera, const RealismProfile& profile) {
  CameraConfig scaled = camera;
  scaled.footprint_m *= 1 + profile.camera_scale_error;
  return scaled;
}

FrameTiming draw_frame_timing(const RealismProfile& p, std::mt19937& rng) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double jitter = 2 * unit(rng) - 1, drop = unit(rng), repeat = unit(rng);
  const double frame_s = 1.0 / p.camera_fps;
  FrameTiming t;
  t.delay_s = std::max(0.0, p.delay_s + p.delay_jitter_s * jitter);
  t.wait_s = drop < p.frame_drop_p ? frame_s : 0.0;
  t.older_s = repeat < p.frame_repeat_p ? frame_s : 0.0;
  return t;
}

CameraMount draw_mount(const RealismProfile& p, std::mt19937& rng) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  CameraMount mount{p.mount_x_m, p.mount_y_m, p.mount_yaw_rad};
  mount.x_m += p.mount_jitter_m * unit(rng);
  mount.y_m += p.mount_jitter_m * unit(rng);
  mount.yaw_rad += p.mount_jitter_rad * unit(rng);
  return mount;
}

double Lighting::gain_at(double t_s) const {
  return base_gain * (1.0 + drift * std::sin(2.0 * M_PI * t_s / period_s + phase_rad));
}

Lighting draw_lighting(const RealismProfile& p, double base_gain, std::mt19937& rng) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::uniform_real_distribution<double> phase(0.0, 2.0 * M_PI);
  Lighting lighting;
  lighting.base_gain = base_gain * (1.0 + p.light_jitter * unit(rng));
  lighting.drift = p.light_drift;
  lighting.period_s = p.light_period_s;
  lighting.phase_rad = phase(rng);
  return lighting;
}

std::vector<double> exposure_times(double t_mid_s, double exposure_s, int samples) {
  if (samples <= 1 || !(exposure_s > 0)) return {t_mid_s};
  std::vector<double> times(samples);
  for (int i = 0; i < samples; ++i) times[i] = t_mid_s + exposure_s * ((i + 0.5) / samples - 0.5);
  return times;
}

double motion_px(const PlanarPose& a, const PlanarPose& b, const CameraConfig& camera) {
  const double metres_per_px = camera.footprint_m / camera.resolution_px;
  const double corner_radius_px = camera.resolution_px / std::sqrt(2.0);
  return (b.position_m() - a.position_m()).norm() / metres_per_px + std::abs(b.yaw_rad - a.yaw_rad) * corner_radius_px;
}

}  // namespace vpf::sim
