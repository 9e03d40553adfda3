#pragma once
// Realism profiles: how far the simulated cell departs from an ideal one. A profile sets the
// motion mode and the arm's dynamics (the gateway's, cell_motion.h), the image-to-motion delay, the camera exposure
// (motion blur), the camera mount error, the sensor noise and the lighting drift. It never changes the kinematic robot
// model: that is --robot's (the KR 6 R900 reaches only 1.0 x 0.44 m of the bench).
//
// Contract:
// - `ideal` (the default) leaves every effect off; SimWorld then runs exactly as it did before
//   profiles existed (bit-identical images and outcomes). is_ideal() says whether a profile,
//   after overrides, is in that state (noise_sd aside: the plain camera has noise too).
// - `motion` is the one key that takes a word (settle | stream); every other key a number.
// - parse_realism("NAME[:key=value,...]") returns the named profile with the overrides applied,
//   or throws one UsageError naming --realism, the key and its allowed range.
// - Every parameter has a unit in its key, a documented range and, per profile, a source
//   ([ours] where neither the paper nor a manual gives one); realism_help_text() lists them.

#include <random>
#include <string>
#include <vector>

#include "robot_gateway/rsi/kr6_cell.h"

namespace vpf::sim {

struct RealismProfile {
  std::string name = "ideal";
  // How a step moves the arm, as `vpf gateway`'s env.motion (robot_gateway/rsi/kr6_cell.h):
  // settle waits until the arm has arrived and shows it at rest; stream chains every action
  // onto the goal each control step and shows the arm moving.
  gateway::MotionMode motion = gateway::MotionMode::kSettle;
  // The arm (sim_publisher/env/cell_motion.h, the gateway's own motion limiter and arm
  // model): every RSI cycle the commanded TCP moves toward the goal within a speed, an
  // acceleration and a turn limit; a correction reaches the set-point correction_delay_cycles
  // later and the measured TCP lags the set-point by a first-order servo_tau_s.
  double rsi_cycle_s = 0.004;          // correction cycle
  double max_speed_m_s = 0;            // 0 = the most the gateway allows (2 m/s)
  double max_accel_m_s2 = 0;           // 0 = none
  double max_turn_deg_s = 0;           // 0 = the most the gateway allows (720 deg/s)
  double max_turn_accel_deg_s2 = 0;    // 0 = none
  double servo_tau_s = 0;              // 0 = none
  double correction_delay_cycles = 0;  // an integer (kept as double for the shared table)
  // settle: a step is done once the commanded TCP is this slow and commands and measured
  // TCP this close to the goal (or after step_timeout_s).
  double settle_speed_m_s = gateway::kKr6RsiSettle.settle_speed_m_s;
  double settle_distance_m = gateway::kKr6RsiSettle.settle_distance_m;
  double settle_turn_deg = gateway::kKr6RsiSettle.settle_turn_deg;
  double step_timeout_s = gateway::kKr6RsiSettle.step_timeout_s;
  // Image timing: the action answers an image delay_s old (camera transfer + inference).
  // stream: the image shows the TCP delay_s before the step's motion begins (middle of the
  // exposure); settle: it shows the arm at rest, and the step lasts delay_s longer.
  // Blurred over exposure_s with blur_samples renders.
  double delay_s = 0;
  // What a real camera adds to that: per step, a uniform +-delay_jitter_s on delay_s; a frame
  // lost with frame_drop_p (the image comes one frame period, 1 / camera_fps, later: the arm
  // moves on meanwhile); a frame delivered twice with frame_repeat_p (the image shows the arm
  // one frame period earlier). And a camera mounted higher or lower than measured: it sees a
  // footprint camera_scale_error larger (a fraction) than --camera-footprint says.
  double delay_jitter_s = 0;
  double frame_drop_p = 0, frame_repeat_p = 0;
  double camera_fps = 60;
  double camera_scale_error = 0;
  double exposure_s = 0;
  double blur_samples = 1;  // an integer, kept as double for the shared parameter table
  // Camera mount relative to the TCP (tool frame: x = image right, y = image up), plus a
  // per-episode uniform jitter of +-mount_jitter_m per axis and +-mount_jitter_rad.
  double mount_x_m = 0, mount_y_m = 0, mount_yaw_rad = 0;
  double mount_jitter_m = 0, mount_jitter_rad = 0;
  // Camera: sensor noise (0-255 units; --noise wins when given) and lighting: the gain is
  // x (1 + u) x (1 + light_drift sin(2 pi t / light_period_s + phase)), u uniform in
  // +-light_jitter and the phase uniform in [0, 2 pi), both drawn per episode from its seed.
  double noise_sd = 0;
  double light_drift = 0, light_period_s = 20, light_jitter = 0;

  bool is_ideal() const;
};

// One parameter of the table: its key, unit, range and meaning.
struct RealismParameter {
  const char* key;
  const char* unit;
  double min, max;
  bool integer;
  const char* meaning;
  double RealismProfile::*field;
};
const std::vector<RealismParameter>& realism_parameters();

// One built-in profile: its values and, per key, where the value comes from.
struct RealismSource {
  const char* key;
  const char* source;
};
struct RealismPreset {
  RealismProfile profile;
  const char* summary;
  std::vector<RealismSource> sources;
};
const std::vector<RealismPreset>& realism_presets();  // ideal first

// "NAME" or "NAME:key=value,key=value". Throws UsageError (see the contract).
RealismProfile parse_realism(const std::string& text);

// The dead time of a profile in control steps: what passes from the image to the arm being
// where the action sent it (image delay, RSI's correction delay, servo lag), rounded up; 0
// in settle mode (the image shows the arm at rest on its last goal) and in the ideal cell.
int dead_time_steps(const RealismProfile& profile, double control_step_s);

// A corrective label's gain K (the fraction of the offset it takes back in one step) for
// that dead time d [ours]: the loop x(k+1) = x(k) - K x(k - d) is stable only for
// K < 2 sin(pi / (2 (2 d + 1))) (1 at d = 1, 0.618 at d = 2); half that, a gain margin of 2,
// and 1 (straight back, the label of before) without dead time.
double corrective_gain_for(const RealismProfile& profile, double control_step_s);

// This episode's cell under domain randomisation (SimConfig::randomise_cell = spread): the
// servo lag, delay_s and the acceleration limit times U[1 - spread, 1 + spread], drawn from
// rng (three draws, whatever the spread), each kept inside its parameter's range.
RealismProfile randomised_cell(const RealismProfile& profile, double spread, std::mt19937& rng);

std::string realism_help_text();                      // every profile, value, unit, source
std::string describe(const RealismProfile& profile);  // one line for the start banner

}  // namespace vpf::sim
