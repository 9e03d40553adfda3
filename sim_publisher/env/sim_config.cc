#include "sim_publisher/env/sim_config.h"

#include "task/episode_tracker.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace vpf::sim {

uint32_t effective_max_steps(const SimConfig& config, double path_length_m, size_t waypoint_count) {
  return config.max_steps ? config.max_steps : task::default_max_steps(path_length_m, waypoint_count);
}

const char* heading_name(HeadingMode heading) {
  return heading == HeadingMode::fixed ? "fixed" : heading == HeadingMode::follow ? "follow" : "action";
}

Conventions sim_conventions(const SimConfig& c) {
  Conventions conventions;
  conventions.heading = heading_name(c.heading);
  conventions.camera_footprint_m = c.camera.footprint_m;
  conventions.image_width_px = conventions.image_height_px = static_cast<uint32_t>(c.camera.resolution_px);
  // A realistic settle step lasts until the arm has arrived (0, as vpf gateway's settle says).
  const bool settles = !c.realism.is_ideal() && c.realism.motion == gateway::MotionMode::kSettle;
  conventions.control_step_s = settles ? 0 : c.control_step_s;
  conventions.max_turn_per_step_rad = c.max_turn_rad_s * c.control_step_s;
  conventions.robot = c.robot;
  return conventions;
}

std::string describe(const SimConfig& c) {
  const char* heading = heading_name(c.heading);
  char text[1024];
  std::snprintf(
      text, sizeof text,
      "mode %s, env %u, robot %s%s%s, path %s (%s%s), episodes %u, seed %llu\n"
      "  control step %.0f ms (%d physics sub-steps), max speed %.2f m/s, heading %s, actions in the %s frame\n"
      "  camera %dx%d px over %.0f mm, brightness x%.2f, noise sd %.1f; workbench %s, line %.1f mm%s\n"
      "  episode ends: off track > %.0f mm, %s steps; start jitter +-%.1f mm, +-%.1f deg",
      c.mode == SimMode::expert ? "expert"
      : c.mode == SimMode::env  ? "env"
                                : "camera",
      c.env_id, c.robot.c_str(), c.urdf_file.empty() ? "" : " from ", c.urdf_file.c_str(), c.path.c_str(),
      c.alternate_directions ? "both directions"
      : c.direction > 0      ? "+x"
                             : "-x",
      c.smoothing_weight > 0 ? ", smoothed" : "", c.episodes, static_cast<unsigned long long>(c.seed),
      c.control_step_s * 1e3, c.physics_substeps, c.max_speed_m_s, heading,
      c.camera_frame_actions ? "camera" : "workbench", c.camera.resolution_px, c.camera.resolution_px,
      c.camera.footprint_m * 1e3, c.camera.brightness_gain, c.camera.noise_sd,
      c.workbench_image ? c.workbench_image->file.c_str() : "drawn from the path", c.workbench.line_width_m * 1e3,
      c.randomisation.enabled ? ", randomised per episode" : "", c.off_track_m * 1e3,
      c.max_steps ? std::to_string(c.max_steps).c_str() : "3 x length / 15 mm", c.start_jitter.lateral_m * 1e3,
      c.start_jitter.yaw_rad * 180 / M_PI);
  return std::string(text) + "\n  " + describe(c.realism);
}

}  // namespace vpf::sim
