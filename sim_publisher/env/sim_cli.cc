#include "sim_publisher/env/sim_cli.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "pipeline/errors.h"

namespace vpf::sim {
namespace {

double positive(const CliArgs& args, const std::string& name) {
  const double value = args.get_double(name);
  if (!(value > 0)) throw UsageError("option '--" + name + "' must be > 0, got '" + args.get(name) + "'");
  return value;
}

double non_negative(const CliArgs& args, const std::string& name) {
  const double value = args.get_double(name);
  if (value < 0) throw UsageError("option '--" + name + "' must be >= 0, got '" + args.get(name) + "'");
  return value;
}

template <class T>
T one_of(const CliArgs& args, const std::string& name, std::initializer_list<std::pair<const char*, T>> choices) {
  const std::string value = args.get(name);
  std::string valid;
  for (const auto& [text, choice] : choices) {
    if (value == text) return choice;
    valid += std::string(valid.empty() ? "" : ", ") + text;
  }
  throw UsageError("option '--" + name + "' must be one of " + valid + "; got '" + value + "'");
}

std::optional<WorkbenchImage> workbench_image_from(const CliArgs& args) {
  if (!args.has("workbench-image")) return std::nullopt;
  WorkbenchImage image;
  image.file = args.get("workbench-image");
  image.pixels_per_m = positive(args, "workbench-scale");
  const std::string origin = args.get("workbench-origin");
  if (std::sscanf(origin.c_str(), "%lf,%lf", &image.origin_col_px, &image.origin_row_px) != 2)
    throw UsageError("option '--workbench-origin' expects COL,ROW in pixels, got '" + origin + "'");
  return image;
}

// --realism: the profile with its overrides; `--realism help` prints the table and exits 0
// like --help (here, so that `vpf eval`, which shares these options, gets it too).
RealismProfile realism_from(const CliArgs& args) {
  const std::string text = args.get("realism");
  if (text == "help") {
    std::fputs(realism_help_text().c_str(), stdout);
    std::fflush(stdout);
    std::exit(0);
  }
  return parse_realism(text);
}

// --start-jitter M[,DEG]: lateral range in metres, optional heading range in degrees.
StartJitter start_jitter_from(const CliArgs& args) {
  const std::string text = args.get("start-jitter");
  const auto number = [](const std::string& item, double& out) {
    char* end = nullptr;
    out = std::strtod(item.c_str(), &end);
    return !item.empty() && *end == '\0';
  };
  const size_t comma = text.find(',');
  StartJitter j;
  double degrees = 0;
  const bool ok = number(text.substr(0, comma), j.lateral_m) &&
                  (comma == std::string::npos || number(text.substr(comma + 1), degrees));
  if (!ok || !(j.lateral_m >= 0 && j.lateral_m <= 0.05) || !(degrees >= 0 && degrees <= 45))
    throw UsageError("option '--start-jitter' expects M[,DEG] with 0 <= M <= 0.05 m and 0 <= DEG <= 45, got '" + text +
                     "'");
  j.yaw_rad = degrees * M_PI / 180.0;
  return j;
}

}  // namespace

void add_sim_options(CliArgs& a, SimOptionScope scope) {
  const SimConfig d;
  const bool publishing = scope == SimOptionScope::sim;
  if (publishing) {
    a.add_option("mode", "expert|env|camera",
                 "expert: publish demonstrations; env: lock-step RL environment; camera: the camera twin of env K "
                 "(renders vpf/robot_state poses into vpf/camera_frame)",
                 "expert");
    a.add_option("env-id", "K", "id of this environment (several sims can share a domain)", "0");
    a.add_option("camera-fps", "F", "camera mode: frames per second at most", "60");
  }
  a.add_option("robot", "irb4600|kr6r900", "robot model (its URDF ships in sim_publisher/robots)", d.robot);
  a.add_option("urdf", "FILE", "use this URDF instead of the shipped one");
  a.add_option("path", "train|test|NAME|generated[:S]|FILE.csv",
               "path to follow: built-in (train, test, uturn, spiral, sarcs, corners), generated (a new random "
               "path of lines and arcs every episode, from its seed [ours]; generated:S the path of seed S), or a CSV "
               "file (header x_m,y_m, metres)" +
                   std::string(publishing ? "" : " (paper §7: the test path)"),
               publishing ? d.path : "test");
  a.add_option("resample", "M", "resample the path to this spacing (m)", "0");
  a.add_option("smooth", "W", "smooth the path (least squares via CHOLMOD, weight W)", "0");
  if (publishing) {
    a.add_option("direction", "+x|-x|both", "travel direction; both alternates per episode (expert)", "+x");
    a.add_option("episodes", "N", "expert mode: episodes to publish", "1");
  } else {
    a.add_option("direction", "+x|-x|both", "travel direction; both alternates per run (paper §7: +x and -x)", "both");
  }
  a.add_option("seed", "N", "seed of the first episode (randomisation, noise)", "1");
  a.add_option("control-step", "S", "control step in seconds (paper: 32 ms)", "0.032");
  a.add_option("substeps", "N", "physics sub-steps per control step", std::to_string(d.physics_substeps));
  a.add_option("max-speed", "M/S", "TCP speed limit", "1.0");
  a.add_option("max-turn", "RAD/S", "camera yaw rate limit", "4.0");
  a.add_option("heading", "follow|fixed|action",
               "who turns the camera about z: follow = faces the travel direction; fixed = paper-style", "follow");
  a.add_option("action-frame", "camera|workbench", "frame of expert actions (applied actions carry their own)",
               "camera");
  a.add_option("off-track", "M", "end the episode beyond this distance to the path", "0.1");
  a.add_option("max-steps", "N", "step limit per episode (0: 3 x path length / 15 mm, at least waypoints + 10)", "0");
  a.add_option("start-jitter", "M[,DEG]",
               "start each episode off the first waypoint: uniform +-M across the path and +-DEG of heading, "
               "drawn from the episode seed [ours; 0: on the waypoint]",
               "0");
  a.add_option("camera-footprint", "M", "side of the square the camera sees (m)", "0.096");
  a.add_option("brightness", "GAIN", "camera brightness gain", "1.0");
  a.add_option("noise", "SD", "camera noise standard deviation (0-255 units; unset: the --realism profile's)", "0");
  a.add_option("line-width", "M", "drawn line width (m)", "0.008");
  a.add_switch("randomise", "randomise workbench colours, line width, texture, lighting per episode");
  a.add_option("randomise-cell", "F",
               "[ours] per episode, the --realism cell's servo lag, image delay and acceleration times U[1-F, 1+F] "
               "(0: off)",
               "0");
  a.add_option("workbench-image", "FILE", "use a photo as the workbench texture");
  a.add_option("workbench-scale", "PX/M", "scale of --workbench-image", "1000");
  a.add_option("workbench-origin", "COL,ROW", "pixel of the workbench centre in --workbench-image", "0,0");
  a.add_option("realism", "NAME[:KEY=V,...]",
               "cell realism: ideal | kr6-rsi (the gateway, settle) | kr6-rsi-stream | harsh, optional overrides e.g. "
               "kr6-rsi:delay_s=0.02; sets motion mode, arm dynamics, image delay, blur, camera mount, noise, "
               "lighting, not the robot model (--robot); 'help' lists all",
               d.realism.name);
  a.add_switch("quiet", "no progress lines");
  if (!publishing) return;
  a.add_option("corrective", "K", "expert mode: K extra off-path samples per step, labelled back to the path", "0");
  a.add_option("corrective-offset", "M", "lateral offset range of corrective samples (+-M)", "0.015");
  a.add_option("corrective-yaw", "DEG", "camera yaw range of corrective samples (+-DEG)", "20");
  a.add_option("corrective-gain", "auto|K",
               "fraction of the offset a corrective label takes back in one step; auto: what the --realism "
               "profile's dead time keeps stable (1 in settle and ideal cells, 0.31 in kr6-rsi-stream)",
               "auto");
  a.add_option("rate-hz", "R", "expert mode: steps per second (0: as fast as possible)", "0");
  a.add_switch("batch",
               "expert mode: send observations 8 to a sample on vpf/observation_batch (vpf's readers "
               "take them as single observations; for streaming at full rate)");
  a.add_option("wait-subscribers", "N", "expert mode: wait for N observation subscribers first", "1");
  a.add_option("wait-timeout", "S", "how long to wait for them", "30");
  a.add_option("render-to", "DIR", "also write every camera frame as PNG into DIR");
  a.add_switch("autostart", "env mode: start an episode without waiting for a reset");
}

// The options that shape the world (and the path and episodes), shared with vpf eval.
void read_world_options(const CliArgs& a, SimConfig& c);

SimConfig sim_config_from(const CliArgs& a) {
  SimConfig c;
  read_world_options(a, c);
  if (!a.declared("mode")) return c;  // SimOptionScope::world: SimConfig's defaults for the rest
  c.mode =
      one_of<SimMode>(a, "mode", {{"expert", SimMode::expert}, {"env", SimMode::env}, {"camera", SimMode::camera}});
  c.env_id = static_cast<uint32_t>(a.get_uint("env-id"));
  c.episodes = static_cast<uint32_t>(a.get_uint("episodes"));
  c.corrective_per_step = static_cast<uint32_t>(a.get_uint("corrective"));
  if (c.corrective_per_step > 64) throw UsageError("option '--corrective' must be at most 64");
  c.corrective_offset_m = non_negative(a, "corrective-offset");
  c.corrective_yaw_rad = non_negative(a, "corrective-yaw") * M_PI / 180.0;
  if (a.get("corrective-gain") != "auto") {
    c.corrective_gain = a.get_double("corrective-gain");
    if (!(c.corrective_gain > 0 && c.corrective_gain <= 1))
      throw UsageError("option '--corrective-gain' must be auto or in (0, 1], got '" + a.get("corrective-gain") + "'");
  }
  c.rate_hz = non_negative(a, "rate-hz");
  c.camera_fps = positive(a, "camera-fps");
  if (c.camera_fps > 1000) throw UsageError("option '--camera-fps' must be at most 1000");
  c.wait_subscribers = static_cast<uint32_t>(a.get_uint("wait-subscribers"));
  c.batch_observations = a.get_switch("batch");
  if (c.batch_observations && c.mode != SimMode::expert)
    throw UsageError("option '--batch' is for --mode expert (lock-step envs answer one observation at a time)");
  c.wait_timeout_s = non_negative(a, "wait-timeout");
  c.render_to_dir = a.get("render-to");
  c.autostart = a.get_switch("autostart");
  return c;
}

void read_world_options(const CliArgs& a, SimConfig& c) {
  c.robot = one_of<std::string>(a, "robot", {{"irb4600", "irb4600"}, {"kr6r900", "kr6r900"}});
  c.urdf_file = a.get("urdf");
  c.path = a.get("path");
  c.resample_spacing_m = non_negative(a, "resample");
  c.smoothing_weight = non_negative(a, "smooth");
  const std::string direction = a.get("direction");
  c.alternate_directions = direction == "both";
  c.direction = one_of<int>(a, "direction", {{"+x", +1}, {"x", +1}, {"-x", -1}, {"both", +1}});
  c.seed = a.get_uint("seed");
  c.control_step_s = positive(a, "control-step");
  c.physics_substeps = static_cast<int>(a.get_uint("substeps"));
  if (c.physics_substeps < 1) throw UsageError("option '--substeps' must be >= 1");
  c.max_speed_m_s = positive(a, "max-speed");
  c.max_turn_rad_s = positive(a, "max-turn");
  c.heading = one_of<HeadingMode>(
      a, "heading", {{"fixed", HeadingMode::fixed}, {"follow", HeadingMode::follow}, {"action", HeadingMode::action}});
  c.camera_frame_actions = one_of<bool>(a, "action-frame", {{"workbench", false}, {"camera", true}});
  c.off_track_m = positive(a, "off-track");
  c.max_steps = static_cast<uint32_t>(a.get_uint("max-steps"));
  c.start_jitter = start_jitter_from(a);
  c.camera.footprint_m = positive(a, "camera-footprint");
  c.camera.brightness_gain = positive(a, "brightness");
  c.realism = realism_from(a);
  // The profile's sensor noise, unless --noise says otherwise (then the banner shows that).
  if (a.has("noise")) c.realism.noise_sd = non_negative(a, "noise");
  c.camera.noise_sd = c.realism.noise_sd;
  c.workbench.line_width_m = positive(a, "line-width");
  c.randomisation.enabled = a.get_switch("randomise");
  c.randomise_cell = non_negative(a, "randomise-cell");
  if (c.randomise_cell > 0.9) throw UsageError("option '--randomise-cell' must be in [0, 0.9]");
  if (c.randomise_cell > 0 && c.realism.is_ideal())
    throw UsageError("option '--randomise-cell' needs a realistic --realism profile (the ideal cell has no lag)");
  c.workbench_image = workbench_image_from(a);
  c.quiet = a.get_switch("quiet");
}

}  // namespace vpf::sim
