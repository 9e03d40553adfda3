// The realism parameters (key, unit, range) and the built-in profiles with their sources.
// Values the paper or a manual gives are cited; everything else is [ours].
#include "sim_publisher/env/realism.h"

namespace vpf::sim {

const std::vector<RealismParameter>& realism_parameters() {
  using P = RealismProfile;
  static const std::vector<RealismParameter> table = {
      {"rsi_cycle_s", "s", 0.001, 0.032, false,
       "set-point update period (sub-steps per control step = round(32 ms / it))", &P::rsi_cycle_s},
      {"max_speed_m_s", "m/s", 0, 10, false, "set-point speed limit, 0 = unlimited", &P::max_speed_m_s},
      {"max_accel_m_s2", "m/s^2", 0, 200, false, "set-point acceleration limit, 0 = unlimited", &P::max_accel_m_s2},
      {"servo_tau_s", "s", 0, 0.5, false, "first-order lag of the measured TCP behind the set-point, 0 = none",
       &P::servo_tau_s},
      {"delay_s", "s", 0, 0.2, false,
       "image to motion: the image shows the TCP this long before the step's motion begins", &P::delay_s},
      {"exposure_s", "s", 0, 0.05, false, "exposure time (motion blur), centred on the image time", &P::exposure_s},
      {"blur_samples", "renders", 1, 8, true, "renders averaged over the exposure (skipped below 0.3 px of motion)",
       &P::blur_samples},
      {"mount_x_m", "m", -0.02, 0.02, false, "camera offset from the TCP along image right", &P::mount_x_m},
      {"mount_y_m", "m", -0.02, 0.02, false, "camera offset from the TCP along image up", &P::mount_y_m},
      {"mount_yaw_rad", "rad", -0.2, 0.2, false, "camera rotation about the tool axis", &P::mount_yaw_rad},
      {"mount_jitter_m", "m", 0, 0.01, false, "per-episode mount offset jitter, uniform +- per axis",
       &P::mount_jitter_m},
      {"mount_jitter_rad", "rad", 0, 0.1, false, "per-episode mount rotation jitter, uniform +-", &P::mount_jitter_rad},
      {"noise_sd", "0-255", 0, 64, false, "sensor noise SD per pixel and channel (--noise, when given, wins)",
       &P::noise_sd},
      {"light_drift", "x gain", 0, 0.5, false, "amplitude of the slow sinusoidal brightness drift", &P::light_drift},
      {"light_period_s", "s", 0.1, 3600, false, "period of the brightness drift (random phase per episode)",
       &P::light_period_s},
      {"light_jitter", "x gain", 0, 0.5, false, "per-episode brightness gain jitter, uniform +-", &P::light_jitter},
  };
  return table;
}

namespace {

RealismPreset ideal() {
  RealismPreset p{RealismProfile{}, "today's simulation: exact servo, image taken at rest, no delay, exact mount", {}};
  p.sources = {{"*", "the simulation before profiles (Bullet servo tracks within 1 um; effects off)"}};
  return p;
}

RealismPreset kr6_rsi() {
  RealismProfile r;
  r.name = "kr6-rsi";
  r.rsi_cycle_s = 0.004;
  r.max_speed_m_s = 2.0;
  r.max_accel_m_s2 = 10.0;
  r.servo_tau_s = 0.012;
  r.delay_s = 0.030;
  r.exposure_s = 0.008;
  r.blur_samples = 4;
  r.mount_x_m = 0.0015;
  r.mount_y_m = -0.001;
  r.mount_yaw_rad = 0.0175;
  r.mount_jitter_m = 0.0005;
  r.mount_jitter_rad = 0.0035;
  r.noise_sd = 2;
  r.light_drift = 0.05;
  r.light_period_s = 20;
  r.light_jitter = 0.05;
  RealismPreset p{r, "a KUKA KR 6 R900 sixx corrected through RSI at 4 ms (IPO_FAST), USB camera on a bracket", {}};
  p.sources = {
      {"rsi_cycle_s",
       "KUKA.RSI manual: RSI_ON(#RELATIVE, #IPO_FAST) corrects every 4 ms (robot_gateway/kuka/vpf_rsi.src)"},
      {"max_speed_m_s", "paper (paper 7): the real KR6 ran LIN moves at 2 m/s"},
      {"max_accel_m_s2", "[ours]: 2 m/s reached in 0.2 s; KUKA gives no Cartesian limit for RSI corrections"},
      {"servo_tau_s", "[ours]: about 3 RSI cycles of following lag of the axis position control"},
      {"delay_s",
       "[ours] sum: USB camera transfer ~1 frame at 60 fps (17 ms) + CNN inference ~5 ms (docs/benchmarks.md: "
       "actor+critic "
       "batch 1, 219-228/s here) + RSI pipeline 2 cycles (8 ms: a correction sent in cycle k is interpolated "
       "in k+1 and reaches the axes in k+2)"},
      {"exposure_s", "[ours]: a USB camera at a fixed 1/125 s exposure under bench lighting"},
      {"blur_samples", "[ours]: one render per 2.7 ms of exposure"},
      {"mount_x_m", "[ours]: a hand-made camera bracket is off by ~mm"},
      {"mount_y_m", "[ours]: as mount_x_m"},
      {"mount_yaw_rad", "[ours]: ~1 deg of bracket rotation"},
      {"mount_jitter_m", "[ours]: re-mounting / calibration scatter between sessions"},
      {"mount_jitter_rad", "[ours]: 0.2 deg, as mount_jitter_m"},
      {"noise_sd", "[ours]: USB sensor noise left after INTER_AREA downscaling to 64x64"},
      {"light_drift", "[ours]: slow lighting change (daylight, people passing)"},
      {"light_period_s", "[ours]"},
      {"light_jitter", "[ours]: auto exposure / white balance settling differently per session"},
  };
  return p;
}

RealismPreset harsh() {
  RealismProfile r = kr6_rsi().profile;
  r.name = "harsh";
  r.max_accel_m_s2 = 5.0;
  r.servo_tau_s = 0.03;
  r.delay_s = 0.060;
  r.exposure_s = 0.020;
  r.mount_x_m = 0.003;
  r.mount_y_m = 0.002;
  r.mount_yaw_rad = 0.035;
  r.mount_jitter_m = 0.002;
  r.mount_jitter_rad = 0.0087;
  r.noise_sd = 6;
  r.light_drift = 0.15;
  r.light_period_s = 8;
  r.light_jitter = 0.15;
  RealismPreset p{r, "[ours] a worse cell: slower servo, camera on auto exposure, looser bracket, more lag", {}};
  p.sources = {
      {"rsi_cycle_s", "as kr6-rsi"},
      {"max_speed_m_s", "as kr6-rsi"},
      {"max_accel_m_s2", "[ours]: half of kr6-rsi's (a heavier tool)"},
      {"servo_tau_s", "[ours]: 2.5 x kr6-rsi's (softer gains)"},
      {"delay_s", "[ours]: 2 x kr6-rsi's (a 30 fps camera, a busier PC)"},
      {"exposure_s", "[ours]: auto exposure indoors, 1/50 s"},
      {"blur_samples", "as kr6-rsi"},
      {"mount_x_m", "[ours]: a looser bracket, 2 x kr6-rsi's"},
      {"mount_y_m", "[ours]: as mount_x_m"},
      {"mount_yaw_rad", "[ours]: 2 deg"},
      {"mount_jitter_m", "[ours]: 4 x kr6-rsi's"},
      {"mount_jitter_rad", "[ours]: 0.5 deg"},
      {"noise_sd", "[ours]: 3 x kr6-rsi's (a cheaper sensor, less light)"},
      {"light_drift", "[ours]: 3 x kr6-rsi's"},
      {"light_period_s", "[ours]"},
      {"light_jitter", "[ours]: 3 x kr6-rsi's"},
  };
  return p;
}

}  // namespace

const std::vector<RealismPreset>& realism_presets() {
  static const std::vector<RealismPreset> presets = {ideal(), kr6_rsi(), harsh()};
  return presets;
}

}  // namespace vpf::sim
