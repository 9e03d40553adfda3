#pragma once
// Realism profiles: how far the simulated cell departs from an ideal one. A profile sets the
// servo dynamics, the image-to-motion delay, the camera exposure (motion blur), the camera
// mount error, the sensor noise and the lighting drift. It never changes the kinematic robot
// model: that is --robot's (the KR 6 R900 reaches only 1.0 x 0.44 m of the bench).
//
// Contract:
// - `ideal` (the default) leaves every effect off; SimWorld then runs exactly as it did before
//   profiles existed (bit-identical images and outcomes). is_ideal() says whether a profile,
//   after overrides, is in that state (noise_sd aside: the plain camera has noise too).
// - parse_realism("NAME[:key=value,...]") returns the named profile with the overrides applied,
//   or throws one UsageError naming --realism, the key and its allowed range.
// - Every parameter has a unit in its key, a documented range and, per profile, a source
//   ([ours] where neither the paper nor a manual gives one); realism_help_text() lists them.

#include <string>
#include <vector>

namespace vpf::sim {

struct RealismProfile {
  std::string name = "ideal";
  // Servo (sim_publisher/env/servo_model.h): the set-point moves toward the goal every
  // RSI cycle within a speed and an acceleration limit; the measured TCP lags it.
  double rsi_cycle_s = 0.004;  // set-point update period
  double max_speed_m_s = 0;    // set-point speed limit; 0 = unlimited
  double max_accel_m_s2 = 0;   // set-point acceleration limit; 0 = unlimited
  double servo_tau_s = 0;      // first-order lag of the measured TCP; 0 = none
  // Image timing: the image shows the TCP delay_s before the step's motion begins (middle of
  // the exposure), blurred over exposure_s with blur_samples renders.
  double delay_s = 0;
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

std::string realism_help_text();                      // every profile, value, unit, source
std::string describe(const RealismProfile& profile);  // one line for the start banner

}  // namespace vpf::sim
