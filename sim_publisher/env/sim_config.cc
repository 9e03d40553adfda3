#include "sim_publisher/env/sim_config.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace vpf::sim {

uint32_t effective_max_steps(const SimConfig& config, double path_length_m, size_t waypoint_count) {
  if (config.max_steps) return config.max_steps;
  const double by_length = std::ceil(3.0 * path_length_m / kUsualStep_m);
  return static_cast<uint32_t>(std::max(by_length, static_cast<double>(waypoint_count + 10)));
}

std::string describe(const SimConfig& c) {
  const char* heading = c.heading == HeadingMode::fixed ? "fixed" : c.heading == HeadingMode::follow ? "follow" : "action";
  char text[1024];
  std::snprintf(text, sizeof text,
                "mode %s, env %u, robot %s%s%s, path %s (%s%s), episodes %u, seed %llu\n"
                "  control step %.0f ms (%d physics sub-steps), max speed %.2f m/s, heading %s, actions in the %s frame\n"
                "  camera %dx%d px over %.0f mm, brightness x%.2f, noise sd %.1f; workbench %s, line %.1f mm%s\n"
                "  episode ends: off track > %.0f mm, %s steps; start jitter +-%.1f mm, +-%.1f deg",
                c.mode == SimMode::expert ? "expert" : "env", c.env_id, c.robot.c_str(),
                c.urdf_file.empty() ? "" : " from ", c.urdf_file.c_str(), c.path.c_str(),
                c.alternate_directions ? "both directions" : c.direction > 0 ? "+x" : "-x",
                c.smoothing_weight > 0 ? ", smoothed" : "", c.episodes, static_cast<unsigned long long>(c.seed),
                c.control_step_s * 1e3, c.physics_substeps, c.max_speed_m_s, heading,
                c.camera_frame_actions ? "camera" : "workbench", c.camera.resolution_px, c.camera.resolution_px,
                c.camera.footprint_m * 1e3, c.camera.brightness_gain, c.camera.noise_sd,
                c.workbench_image ? c.workbench_image->file.c_str() : "drawn from the path",
                c.workbench.line_width_m * 1e3, c.randomisation.enabled ? ", randomised per episode" : "",
                c.off_track_m * 1e3, c.max_steps ? std::to_string(c.max_steps).c_str() : "3 x length / 15 mm",
                c.start_jitter.lateral_m * 1e3, c.start_jitter.yaw_rad * 180 / M_PI);
  return std::string(text) + "\n  " + describe(c.realism);
}

}  // namespace vpf::sim
