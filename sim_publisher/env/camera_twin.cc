#include "sim_publisher/env/camera_twin.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <deque>
#include <memory>
#include <random>

#include "pipeline/clock.h"
#include "pipeline/errors.h"
#include "pipeline/reader.h"
#include "pipeline/stop.h"
#include "pipeline/writer.h"
#include "sim_publisher/camera/tcp_camera.h"
#include "sim_publisher/camera/workbench.h"
#include "sim_publisher/env/blur_camera.h"
#include "sim_publisher/env/camera_effects.h"
#include "sim_publisher/env/sim_world.h"
#include "task/path_spec.h"

namespace vpf::sim {
namespace {

struct StampedPose {
  int64_t stamp_ns;
  PlanarPose tcp;
};

// As the sim loads it, less the robot's reach: that is the gateway's and the controller's.
task::Path twin_path(const SimConfig& config) {
  return task::load_task_path(task::resolved_path_spec(config.path, config.seed), path_options(config, nullptr));
}

WorkbenchTexture twin_workbench(const SimConfig& config) {
  if (config.workbench_image) {
    const WorkbenchImage& image = *config.workbench_image;
    return load_workbench_image(image.file, image.pixels_per_m,
                                Eigen::Vector2d(image.origin_col_px, image.origin_row_px));
  }
  return draw_workbench(twin_path(config), config.workbench);
}

// The pose at time t_ns, linear between the two reported poses around it (clamped at the ends).
PlanarPose pose_at(const std::deque<StampedPose>& history, int64_t t_ns) {
  if (t_ns <= history.front().stamp_ns) return history.front().tcp;
  for (size_t i = 1; i < history.size(); ++i) {
    const StampedPose& a = history[i - 1];
    const StampedPose& b = history[i];
    if (t_ns > b.stamp_ns) continue;
    const double u = b.stamp_ns > a.stamp_ns ? double(t_ns - a.stamp_ns) / double(b.stamp_ns - a.stamp_ns) : 1.0;
    const double dyaw = std::remainder(b.tcp.yaw_rad - a.tcp.yaw_rad, 2 * M_PI);
    return {a.tcp.x_m + u * (b.tcp.x_m - a.tcp.x_m), a.tcp.y_m + u * (b.tcp.y_m - a.tcp.y_m), a.tcp.yaw_rad + u * dyaw};
  }
  return history.back().tcp;
}

class CameraTwin {
 public:
  CameraTwin(const SimConfig& config, Participant& participant)
      : config_(config), states_(participant), frames_(participant), rng_(config.seed ^ 0xCA3E5A11ull) {
    const WorkbenchTexture texture = twin_workbench(config);
    realistic_ = !config.realism.is_ideal();
    if (realistic_) {
      blur_ = std::make_unique<BlurCamera>(texture, with_scale_error(config.camera, config.realism));
      mount_ = draw_mount(config.realism, rng_);
      lighting_ = draw_lighting(config.realism, config.camera.brightness_gain, rng_);
    } else {
      camera_ = std::make_unique<TcpCamera>(texture, config.camera);
    }
    if (config.camera.resolution_px != static_cast<int>(msg::IMAGE_WIDTH_PX))
      throw UsageError("--mode camera: vpf/camera_frame carries 64 x 64 images; --resolution must be 64");
    frame_ = std::make_unique<msg::CameraFrame>();
  }

  CameraTwinSummary run() {
    const int64_t start_ns = steady_clock_ns();
    const double fps = config_.camera_fps;
    const int64_t period_ns = static_cast<int64_t>(1e9 / fps);
    int64_t next_frame_ns = start_ns;
    if (!config_.quiet)
      std::fprintf(stderr,
                   "vpf sim [camera for env %u]: rendering vpf/robot_state poses into vpf/camera_frame, %.0f fps\n",
                   config_.env_id, fps);
    while (!stop_requested()) {
      const bool fresh = take_states();
      if (!fresh || steady_clock_ns() < next_frame_ns) continue;
      publish_frame();
      next_frame_ns = std::max(next_frame_ns + period_ns, steady_clock_ns() - period_ns);
    }
    summary_.wall_s = (steady_clock_ns() - start_ns) * 1e-9;
    frames_.wait_acknowledged(std::chrono::seconds(3));
    return summary_;
  }

 private:
  static constexpr int64_t kHistory_ns = 500'000'000;  // poses kept for the exposure

  // Takes every robot state (a reliable writer waits for slow readers); true when one of
  // env K's arrived that has not been rendered yet.
  bool take_states() {
    states_.take_each(
        [&](const Sample<msg::RobotState>& s) {
          if (s.data.key().env_id() != config_.env_id) return;
          ++summary_.robot_states;
          const msg::TcpPose& t = s.data.tcp();
          history_.push_back({s.data.stamp_ns(), {t.x_m(), t.y_m(), t.yaw_rad()}});
          newest_z_m_ = t.z_m();
          while (history_.size() > 2 && history_.back().stamp_ns - history_.front().stamp_ns > kHistory_ns)
            history_.pop_front();
          unrendered_ = true;
        },
        std::chrono::milliseconds(5));
    return unrendered_;
  }

  void publish_frame() {
    const StampedPose& newest = history_.back();
    uint8_t* rgb = frame_->pixels().data();
    if (realistic_)
      render_realistic(newest.stamp_ns, rgb);
    else
      camera_->render(newest.tcp.x_m, newest.tcp.y_m, newest.tcp.yaw_rad, rgb,
                      config_.camera.noise_sd > 0 ? &rng_ : nullptr);
    frame_->env_id(config_.env_id);
    frame_->frame(++summary_.frames);
    frame_->stamp_ns(newest.stamp_ns);
    msg::TcpPose tcp;
    tcp.x_m(newest.tcp.x_m);
    tcp.y_m(newest.tcp.y_m);
    tcp.z_m(newest_z_m_);
    tcp.yaw_rad(newest.tcp.yaw_rad);
    frame_->tcp(tcp);
    frames_.write(*frame_);
    unrendered_ = false;
  }

  // The exposure ends at the state's stamp: blur along the poses of the last exposure_s.
  void render_realistic(int64_t stamp_ns, uint8_t* rgb) {
    const double exposure_s = config_.realism.exposure_s;
    const double end_s = stamp_ns * 1e-9;
    std::vector<PlanarPose> poses;
    for (double t_s :
         exposure_times(end_s - exposure_s / 2, exposure_s, static_cast<int>(config_.realism.blur_samples)))
      poses.push_back(camera_pose(pose_at(history_, static_cast<int64_t>(t_s * 1e9)), mount_));
    const double since_start_s = (steady_clock_ns() - first_render_ns()) * 1e-9;
    blur_->render(poses, lighting_.gain_at(since_start_s), rgb, config_.camera.noise_sd > 0 ? &rng_ : nullptr);
  }

  int64_t first_render_ns() {
    if (first_render_ns_ == 0) first_render_ns_ = steady_clock_ns();
    return first_render_ns_;
  }

  SimConfig config_;
  Reader<msg::RobotState> states_;
  Writer<msg::CameraFrame> frames_;
  std::mt19937 rng_;
  bool realistic_ = false;
  std::unique_ptr<TcpCamera> camera_;
  std::unique_ptr<BlurCamera> blur_;
  CameraMount mount_;
  Lighting lighting_;
  std::unique_ptr<msg::CameraFrame> frame_;  // 12 KB: reused
  std::deque<StampedPose> history_;
  double newest_z_m_ = 0;
  bool unrendered_ = false;
  int64_t first_render_ns_ = 0;
  CameraTwinSummary summary_;
};

}  // namespace

CameraTwinSummary run_camera(const SimConfig& config, Participant& participant) {
  return CameraTwin(config, participant).run();
}

std::string describe(const CameraTwinSummary& s) {
  char text[192];
  std::snprintf(text, sizeof text, "robot states %llu, camera frames %llu, wall %.2f s",
                static_cast<unsigned long long>(s.robot_states), static_cast<unsigned long long>(s.frames), s.wall_s);
  return text;
}

}  // namespace vpf::sim
