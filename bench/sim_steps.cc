// Simulation steps per second on one core, with rendering: one step = render the
// 64x64 camera + IK + Bullet physics (8 sub-steps) + reward. Printed beside real time
// (one 32 ms control step per 32 ms) and the parts measured alone in the same run.
//
//   vpf_bench_sim_steps [--steps N] [--robot irb4600|kr6r900] [--realism NAME[:KEY=V,...]]
// (a realism profile adds the RSI-cycle servo, one more IK, blur renders and lighting).

#include <cstdio>

#include "pipeline/cli_args.h"
#include "pipeline/clock.h"
#include "pipeline/command_main.h"
#include "sim_publisher/env/sim_world.h"

int main(int argc, char** argv) {
  using namespace vpf;
  return run_command("vpf_bench_sim_steps", [&] {
    CliArgs args("vpf_bench_sim_steps", "Simulation steps/s with rendering, one core.");
    args.add_option("steps", "N", "steps to time", "20000");
    args.add_option("robot", "NAME", "robot", "irb4600");
    args.add_option("path", "train|test|FILE.csv", "path (the KR6 reaches only 1.0 x 0.44 m: give it a CSV)", "train");
    args.add_option("realism", "NAME[:KEY=V,...]", "realism profile, as vpf sim --realism", "ideal");
    if (!args.parse(argc, argv)) return kExitOk;
    const uint64_t steps = args.get_uint("steps");
    sim::SimConfig config;
    config.robot = args.get("robot");
    config.path = args.get("path");
    config.realism = sim::parse_realism(args.get("realism"));
    config.camera.noise_sd = config.realism.noise_sd;
    sim::SimWorld world(config);
    uint8_t rgb[12288];

    auto timed = [&](const char* name, bool render, bool physics) {
      world.begin_episode(config.path, +1, 1);
      uint64_t done = 0;
      const int64_t start_ns = steady_clock_ns();
      while (done < steps) {
        if (render) world.observe(rgb);
        if (physics) {
          if (world.expert_done()) world.begin_episode(config.path, done % 2 ? -1 : +1, 1);
          world.apply(world.expert_step(false), false, 0.0);
        }
        ++done;
      }
      const double rate = done / ((steady_clock_ns() - start_ns) * 1e-9);
      std::printf("%-36s %9.0f steps/s  %7.1f us/step  %6.0fx real time\n", name, rate, 1e6 / rate,
                  rate * config.control_step_s);
      return rate;
    };
    std::printf("robot %s, %llu steps, control step %.0f ms (real time = %.2f steps/s), %s\n", config.robot.c_str(),
                static_cast<unsigned long long>(steps), config.control_step_s * 1e3, 1.0 / config.control_step_s,
                sim::describe(config.realism).c_str());
    timed("render only (camera)", true, false);
    timed("physics only (IK + Bullet + reward)", false, true);
    timed("full step (render + physics)", true, true);
    return kExitOk;
  });
}
