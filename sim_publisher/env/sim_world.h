#pragma once
// The simulated world of one environment: the robot in Bullet, the path and its
// workbench texture, the tool camera, and the episode rules. No DDS here: sim_node
// publishes what this computes, so the world is unit-testable on its own.
//
// Contract: call begin_episode() before anything else; observe() renders the camera
// at the current TCP; apply() moves the TCP by one control step and reports the
// reward (Eq. 9), the distance to the path (Eq. 10) and whether the episode ended.
//
// Realism (config.realism, realism.h; `ideal` = all of this off, the code path of before):
// an action's step is added to the goal (chained from the previous goal) and the gateway's
// motion limiter and arm model move the TCP toward it every RSI cycle (cell_motion.h).
// settle: the step lasts until commands and arm have arrived, and observe() shows the arm
// at rest; stream: the step lasts one control step, the TCP is generally still moving when
// it ends, and observe() shows it where it was delay_s before the next step's motion begins.
// Images are blurred over the exposure, through a camera mount that is off by a fixed (and
// per-episode jittered) offset and rotation, under drifting light. Reward and distance stay
// the TCP's; expert labels are the step from the goal to the next waypoint. The sim's clock
// then runs with the cycles (a settle step takes as long as the arm needs).

#include <cstdint>
#include <memory>
#include <random>
#include <string>

#include <Eigen/Core>

#include "sim_publisher/env/camera_effects.h"
#include "sim_publisher/env/pose_history.h"
#include "sim_publisher/env/sim_config.h"
#include "sim_publisher/env/tcp_motion.h"
#include "sim_publisher/robot/bullet_robot.h"
#include "sim_publisher/robot/placement.h"
#include "sim_publisher/robot/robot_model.h"
#include "task/episode_tracker.h"
#include "task/path/path.h"
#include "task/path_spec.h"

namespace vpf::sim {

class BlurCamera;
class CellMotion;
class TcpCamera;
struct WorkbenchTexture;

struct AxisState {  // one control step's joint readings, from Bullet
  JointVector position_rad, velocity_rad_s, torque_nm, power_w;
};

class SimWorld;

// How the sim loads a path (resampling, smoothing, and with `world` the robot's reach).
task::PathOptions path_options(const SimConfig& config, const SimWorld* world);
// The episode rules the sim scores with: max_steps 0 = the config's limit for this path.
task::EpisodeRules sim_episode_rules(const SimConfig& config, const task::Path& path, uint32_t max_steps);

class SimWorld {
 public:
  explicit SimWorld(const SimConfig& config);  // loads the robot; throws on a bad URDF
  ~SimWorld();

  // Loads (or reuses) the path, redraws the workbench when it changed or is
  // randomised, and puts the TCP at the path's first waypoint, facing along it.
  // max_steps: 0 = the config's limit.
  void begin_episode(const std::string& path_spec, int direction, uint64_t seed, uint32_t max_steps = 0);

  void observe(uint8_t* rgb_out);  // 64 x 64 x 3 RGB at the current TCP pose
  task::StepOutcome apply(const Eigen::Vector2d& step_m, bool camera_frame, double dyaw_rad);
  void stop_episode();  // ends a running episode as END_STOPPED (reset / shutdown)

  // The expert's label for the current state: the step to the next waypoint (from the goal).
  Eigen::Vector2d expert_step(bool camera_frame) const;
  // The goal has passed the last waypoint (and, with a lagging servo, the episode ended:
  // the expert then holds the goal while the TCP settles onto the path's end).
  bool expert_done() const;

  // Corrective supervision: a pose pushed off the path beside the TCP (lateral offset
  // along the path normal, extra camera yaw), its camera image, and the expert step from
  // there to the next waypoint. The robot does not move.
  PlanarPose perturbed_pose(double lateral_m, double dyaw_rad) const;
  // With realism, the view observe() would give, shifted by how far `pose` is from the goal.
  void observe_at(const PlanarPose& pose, uint8_t* rgb_out);
  Eigen::Vector2d expert_step_from(const PlanarPose& pose, bool camera_frame) const;
  // A corrective sample's label: the expert step from the goal plus the gain (config's, or
  // auto: corrective_gain_for the profile) times the way back from `pose` to the goal; at
  // gain 1, expert_step_from(pose).
  Eigen::Vector2d corrective_step_from(const PlanarPose& pose, bool camera_frame) const;
  double corrective_gain() const;

  PlanarPose tcp() const { return measured_tcp_; }    // from Bullet's joints (forward kinematics)
  PlanarPose goal() const { return commanded_tcp_; }  // where the actions so far lead
  bool realistic() const { return realistic_; }       // config.realism is not ideal
  double tcp_height_m() const;
  const AxisState& axes() const { return axes_; }
  const task::EpisodeTracker& episode() const { return tracker_; }
  const task::Path& path() const { return path_; }
  int direction() const { return direction_; }
  int64_t sim_time_ns() const;
  const SimConfig& config() const { return config_; }
  // Checks that the robot reaches every waypoint at the tool height (any yaw used).
  bool reachable(const Eigen::Vector2d& point_m, double yaw_rad) const;

 private:
  task::Path load_path(const std::string& path_spec) const;
  void rebuild_workbench(uint64_t seed);
  void move_robot_to(const PlanarPose& pose);
  bool has_camera() const { return camera_ || blur_camera_; }
  void read_joints(double yaw_reference_rad);  // Bullet -> axes_, measured_tcp_
  double step_start_s() const;                 // sim time at the start of the next step
  // Realism (sim_world_realism.cc).
  void begin_realism(uint64_t seed);
  task::StepOutcome apply_realistic(const Eigen::Vector2d& step_m, bool camera_frame, double dyaw_rad);
  void observe_realistic(const PlanarPose& shift, uint8_t* rgb_out);
  int servo_cycles() const;
  bool settle_mode() const;
  int cycles_for(double duration_s) const;  // RSI cycles in a duration, rounded
  double run_cell_cycle();
  double move_bullet_to_cell();

  SimConfig config_;
  RobotModel model_;
  RobotPlacement placement_;
  std::unique_ptr<BulletRobot> bullet_;
  JointVector q_command_;
  std::string loaded_path_spec_;
  task::Path path_file_order_, path_;
  int direction_ = +1;
  std::unique_ptr<WorkbenchTexture> texture_;
  std::unique_ptr<TcpCamera> camera_;
  std::mt19937 noise_rng_;
  PlanarPose commanded_tcp_, measured_tcp_;
  size_t next_waypoint_ = 1;
  AxisState axes_;
  task::EpisodeTracker tracker_;
  // Realism state (unused when ideal).
  bool realistic_ = false;
  std::unique_ptr<CellMotion> cell_;
  int cycles_since_bullet_ = 0;
  std::unique_ptr<BlurCamera> blur_camera_;
  JointVector q_goal_;  // IK of the goal: the reach check and the seed for the next goal
  PoseHistory history_;
  CameraMount mount_;
  Lighting lighting_;
  RealismProfile cell_profile_;  // this episode's cell (config.realism, or randomised from it)
  std::mt19937 frame_rng_;       // this episode's frame timing draws (camera_effects.h)
  FrameTiming frame_;            // of the next observation
};

}  // namespace vpf::sim
