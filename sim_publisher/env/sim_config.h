#pragma once
// Everything that defines a simulated world and how it is driven. Plain struct with
// defaults (the paper's where it gives one, cited; [ours] where it does not).
// Filled from flags by sim_cli.cc; printed at start.

#include <cstdint>
#include <optional>
#include <string>

#include "pipeline/conventions.h"
#include "sim_publisher/camera/camera_config.h"
#include "sim_publisher/camera/workbench.h"
#include "sim_publisher/camera/workbench_randomisation.h"
#include "sim_publisher/env/realism.h"

namespace vpf::sim {

enum class SimMode { expert, env, camera };

// Who turns the camera about z (paper §1 "Which way is forward?").
enum class HeadingMode {
  fixed,   // yaw stays at its start value: the paper-style fixed orientation
  follow,  // the sim turns the camera to face each step's direction of travel
  action,  // the policy turns it: Action.dyaw_rad
};

struct WorkbenchImage {  // a photo used as the workbench texture
  std::string file;
  double pixels_per_m = 1000.0;
  double origin_col_px = 0.0, origin_row_px = 0.0;
};

struct StartJitter {  // see jittered_start() in tcp_motion.h
  double lateral_m = 0, yaw_rad = 0;
};

struct SimConfig {
  SimMode mode = SimMode::expert;
  uint32_t env_id = 0;
  std::string robot = "irb4600";      // paper §2: the paper's simulated robot is the ABB IRB4600-40
  std::string urdf_file;              // empty: the shipped URDF of `robot`
  std::string path = "train";         // "train", "test" or a CSV file
  double resample_spacing_m = 0;      // > 0: resample the path to this spacing
  double smoothing_weight = 0;        // > 0: CHOLMOD least-squares smoothing of the path
  int direction = +1;                 // +1: waypoints in file order ("+x"), -1: reversed ("-x")
  bool alternate_directions = false;  // expert mode: +x, -x, +x, ... per episode
  uint32_t episodes = 1;              // expert mode
  // Corrective supervision (DART/DAgger style, beyond the paper): per on-path sample, this
  // many extra samples rendered at a pose pushed off the path (lateral offset uniform in
  // +-corrective_offset_m, camera yaw in +-corrective_yaw_rad), labelled with the expert
  // step that leads back to the next waypoint. Their step ids are kCorrectiveStepBase + ...
  uint32_t corrective_per_step = 0;
  double corrective_offset_m = 0.015;
  double corrective_yaw_rad = 0.349;  // 20 degrees
  // How much of the offset a corrective label takes back in one step; < 0 = auto, the gain
  // the profile's dead time allows (corrective_gain_for in realism.h).
  double corrective_gain = -1;
  uint64_t seed = 1;

  double control_step_s = 0.032;  // paper §2: basic time step 32 ms
  int physics_substeps = 8;       // 8 x 4 ms Bullet steps per control step [ours]
  double max_speed_m_s = 1.0;     // TCP speed limit [ours]; expert steps need <= 0.63 m/s
  // Camera yaw rate limit [ours]: below the wrist's A6 speed (IRB4600 360 deg/s, KR6 615 deg/s),
  // so turning never saturates the axis and drags the TCP off its line; on tighter curves
  // the heading lags the path a little, which camera-frame actions absorb.
  double max_turn_rad_s = 4.0;
  // [ours] paper §1 "Which way is forward?": by default the camera turns to face the
  // direction of travel and actions are in the camera frame, so one image always says
  // which way to go, on any path (U-turns, spirals, the back-and-forth training path).
  // --heading fixed --action-frame workbench is the paper-style fixed orientation.
  HeadingMode heading = HeadingMode::follow;
  bool camera_frame_actions = true;  // expert labels in the camera frame

  double off_track_m = 0.1;              // episode ends beyond this distance (Eq. 9's last band) [ours]
  uint32_t max_steps = 0;                // 0: from the path's length, see effective_max_steps [ours]
  double completion_tolerance_m = 0.01;  // within this arc length of the end = complete [ours]
  StartJitter start_jitter;              // per-episode start pose jitter [ours]; zero: on the first waypoint

  CameraConfig camera;
  WorkbenchStyle workbench;
  WorkbenchRandomisation randomisation;
  std::optional<WorkbenchImage> workbench_image;
  // Servo dynamics, image delay, blur, mount error, lighting (realism.h); `ideal` = none.
  // Its noise_sd is already in camera.noise_sd (sim_cli.cc: unless --noise was given).
  RealismProfile realism;
  // [ours] Domain randomisation of the cell: each episode scales the servo lag, the image delay
  // and the acceleration limit by a factor drawn uniformly in [1 - F, 1 + F] from its seed
  // (0 = off; a realistic profile only), so a policy meets a range of robots, not one.
  double randomise_cell = 0;

  double rate_hz = 0;               // expert mode pacing; 0 = as fast as readers take it
  double camera_fps = 60;           // camera mode: frames per second at most
  uint32_t wait_subscribers = 1;    // expert mode: wait for this many observation readers
  bool batch_observations = false;  // expert mode: observations 8 to a sample on vpf/observation_batch
  double wait_timeout_s = 30;
  std::string render_to_dir;  // non-empty: also write every frame as PNG there
  bool autostart = false;     // env mode: begin an episode without waiting for a reset
  bool quiet = false;
};

// The step limit of an episode [ours]: config.max_steps when set, else the task's default for
// the path (task::default_max_steps: 3 x length / 15 mm, at least waypoints + 10).
uint32_t effective_max_steps(const SimConfig& config, double path_length_m, size_t waypoint_count);
std::string describe(const SimConfig& config);  // one line per group, for the start banner
const char* heading_name(HeadingMode heading);  // "fixed", "follow", "action"
// What this world's images and steps follow, as vpf/env_info advertises and checkpoints record.
Conventions sim_conventions(const SimConfig& config);

}  // namespace vpf::sim
