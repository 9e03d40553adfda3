// The realism parameters (key, unit, range) and the built-in profiles with their sources.
// Values the paper or a manual gives are cited; everything else is [ours].
#include "sim_publisher/env/realism.h"

#include <string>

namespace vpf::sim {

const std::vector<RealismParameter>& realism_parameters() {
  using P = RealismProfile;
  static const std::vector<RealismParameter> table = {
      {"rsi_cycle_s", "s", 0.001, 0.032, false,
       "RSI correction cycle (stream: cycles per control step = round(32 ms / it))", &P::rsi_cycle_s},
      {"max_speed_m_s", "m/s", 0, 2, false, "TCP speed limit, 0 = the gateway's most (2 m/s)", &P::max_speed_m_s},
      {"max_accel_m_s2", "m/s^2", 0, 200, false, "TCP acceleration limit, 0 = none", &P::max_accel_m_s2},
      {"max_turn_deg_s", "deg/s", 0, 720, false, "tool turn (A) rate limit, 0 = the gateway's most (720 deg/s)",
       &P::max_turn_deg_s},
      {"max_turn_accel_deg_s2", "deg/s^2", 0, 1e5, false, "tool turn acceleration limit, 0 = none",
       &P::max_turn_accel_deg_s2},
      {"servo_tau_s", "s", 0, 0.5, false, "first-order lag of the measured TCP behind the set-point, 0 = none",
       &P::servo_tau_s},
      {"correction_delay_cycles", "cycles", 0, 10, true, "RSI cycles from a correction to the set-point (0, 1: next)",
       &P::correction_delay_cycles},
      {"settle_speed_m_s", "m/s", 1e-4, 0.1, false, "settle: the step is done once the commanded TCP is this slow",
       &P::settle_speed_m_s},
      {"settle_distance_m", "m", 1e-5, 0.01, false, "settle: ... and commanded and measured TCP this close to the goal",
       &P::settle_distance_m},
      {"settle_turn_deg", "deg", 1e-3, 5, false, "settle: ... and A this close to the goal's", &P::settle_turn_deg},
      {"step_timeout_s", "s", 0.1, 10, false, "settle: a step not done by then ends anyway", &P::step_timeout_s},
      {"delay_s", "s", 0, 0.2, false,
       "image to action (camera + inference); stream: the image shows the TCP this long before the step's motion "
       "begins; settle: the step lasts this much longer",
       &P::delay_s},
      {"delay_jitter_s", "s", 0, 0.05, false, "per-step uniform +- on delay_s (frame age, inference time)",
       &P::delay_jitter_s},
      {"frame_drop_p", "probability", 0, 0.5, false,
       "per step: the frame is lost and the image comes one frame period later", &P::frame_drop_p},
      {"frame_repeat_p", "probability", 0, 0.5, false,
       "per step: the camera repeats its last frame, the image is one frame period older", &P::frame_repeat_p},
      {"camera_fps", "1/s", 1, 1000, false, "the camera's frame rate (the period of a lost or repeated frame)",
       &P::camera_fps},
      {"camera_scale_error", "fraction", -0.1, 0.1, false,
       "the camera sees a footprint this much larger than --camera-footprint (height off)", &P::camera_scale_error},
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

// The KR 6 cell's arm and timing from the one table (robot_gateway/rsi/kr6_cell.h), which the
// gateway's defaults come from too.
void set_cell(RealismProfile& r, const gateway::CellParameters& c) {
  r.motion = c.motion;
  r.rsi_cycle_s = c.rsi_cycle_s;
  r.max_speed_m_s = c.max_speed_m_s;
  r.max_accel_m_s2 = c.max_accel_m_s2;
  r.max_turn_deg_s = c.max_turn_deg_s;
  r.max_turn_accel_deg_s2 = c.max_turn_accel_deg_s2;
  r.servo_tau_s = c.servo_tau_s;
  r.correction_delay_cycles = c.correction_delay_cycles;
  r.settle_speed_m_s = c.settle_speed_m_s;
  r.settle_distance_m = c.settle_distance_m;
  r.settle_turn_deg = c.settle_turn_deg;
  r.step_timeout_s = c.step_timeout_s;
  r.delay_s = c.camera_latency_s;
}

// The camera and its bracket on the KR 6 (both motion modes).
void set_kr6_camera(RealismProfile& r) {
  r.delay_jitter_s = 0.005;
  r.frame_drop_p = 0.01;
  r.frame_repeat_p = 0.01;
  r.camera_fps = 60;
  r.camera_scale_error = 0.01;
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
}

std::vector<RealismSource> kr6_sources() {
  std::vector<RealismSource> sources;
  for (const gateway::CellSource* c = gateway::kr6_cell_sources(); c->field != nullptr; ++c) {
    if (std::string(c->field) == "camera_latency_s")
      sources.push_back({"delay_s", c->source});
    else if (std::string(c->field) != "control_step_s")
      sources.push_back({c->field, c->source});
  }
  sources.insert(
      sources.end(),
      {
          {"motion", "robot_gateway/rsi/kr6_cell.h: the gateway's env.motion of this cell"},
          {"delay_jitter_s", "[ours]: frame age at 60 fps varies by up to a frame, inference by ~1 ms"},
          {"frame_drop_p", "[ours]: a USB camera loses about one frame in a hundred under load"},
          {"frame_repeat_p", "[ours]: and delivers one twice as often (UVC drivers repeat on a late frame)"},
          {"camera_fps", "[ours]: a 60 fps USB camera, as delay_s's transfer time assumes"},
          {"camera_scale_error", "[ours]: the camera's height above the bench measured to 1 % (~1 mm of 96 mm)"},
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
      });
  return sources;
}

RealismPreset kr6_rsi() {
  RealismProfile r;
  r.name = "kr6-rsi";
  set_cell(r, gateway::kKr6RsiSettle);
  set_kr6_camera(r);
  RealismPreset p{r,
                  "the shipped gateway (settle) on a KUKA KR 6 R900 sixx corrected through RSI at 4 ms (IPO_FAST), "
                  "USB camera on a bracket",
                  kr6_sources()};
  return p;
}

RealismPreset kr6_rsi_stream() {
  RealismProfile r;
  r.name = "kr6-rsi-stream";
  set_cell(r, gateway::kKr6RsiStream);
  set_kr6_camera(r);
  RealismPreset p{r, "the same cell streaming: one action per 32 ms control step while the arm moves, at 0.5 m/s",
                  kr6_sources()};
  return p;
}

RealismPreset harsh() {
  RealismProfile r = kr6_rsi_stream().profile;
  r.name = "harsh";
  r.max_accel_m_s2 = 2.0;
  r.servo_tau_s = 0.03;
  r.delay_s = 0.052;
  r.delay_jitter_s = 0.017;
  r.frame_drop_p = 0.05;
  r.frame_repeat_p = 0.05;
  r.camera_fps = 30;
  r.camera_scale_error = 0.03;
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
  RealismPreset p{
      r, "[ours] a worse streaming cell: slower servo, camera on auto exposure, looser bracket, more lag", {}};
  for (const RealismSource& s : kr6_sources()) p.sources.push_back({s.key, "as kr6-rsi-stream"});
  const std::vector<RealismSource> own = {
      {"max_accel_m_s2", "[ours]: half of kr6-rsi-stream's (a heavier tool)"},
      {"servo_tau_s", "[ours]: 2.5 x kr6-rsi's (softer gains)"},
      {"delay_s", "[ours]: a 30 fps camera (33 ms) and a busier PC (~19 ms)"},
      {"delay_jitter_s", "[ours]: a frame at 30 fps plus a busier PC"},
      {"frame_drop_p", "[ours]: 5 x kr6-rsi's"},
      {"frame_repeat_p", "[ours]: 5 x kr6-rsi's"},
      {"camera_fps", "[ours]: a 30 fps camera"},
      {"camera_scale_error", "[ours]: the height guessed to 3 %"},
      {"exposure_s", "[ours]: auto exposure indoors, 1/50 s"},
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
  for (const RealismSource& o : own)
    for (RealismSource& s : p.sources)
      if (std::string(s.key) == o.key) s.source = o.source;
  return p;
}

}  // namespace

const std::vector<RealismPreset>& realism_presets() {
  static const std::vector<RealismPreset> presets = {ideal(), kr6_rsi(), kr6_rsi_stream(), harsh()};
  return presets;
}

}  // namespace vpf::sim
