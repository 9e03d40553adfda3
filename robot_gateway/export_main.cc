// vpf export krl: a followed trajectory as a KUKA KRL program (robot_gateway/krl/krl_export.h).
#include <cstdio>
#include <fstream>

#include "pipeline/cli_args.h"
#include "pipeline/command_main.h"
#include "pipeline/errors.h"
#include "robot_gateway/krl/krl_export.h"
#include "task/path/path_io.h"

int main(int argc, char** argv) {
  using namespace vpf;
  return run_command("vpf export", [&] {
    CliArgs args("vpf export",
                 "Export a trajectory for the real robot.\n"
                 "  vpf export krl --trajectory FILE.csv -o PATH.src [--speed M/S] [--smooth W]\n"
                 "FILE.csv: header x_m,y_m, workbench frame (as `vpf sim` paths).");
    args.allow_positionals("krl", 1, 1);
    args.add_option("trajectory", "FILE.csv", "the trajectory (x_m,y_m per line)");
    args.add_option("output,o", "PATH.src", "the KRL program to write");
    args.add_option("name", "NAME", "KRL program name (DEF NAME)", "vpf_path");
    args.add_option("speed", "M/S", "$VEL.CP (paper: 2 m/s)", "2.0");
    args.add_option("smooth", "W", "least-squares smoothing weight (0: none)", "1.0");
    args.add_option("resample", "M", "resample to this spacing before smoothing (0: keep points)", "0");
    args.add_option("z-mm", "MM", "tool height above the workbench", "200");
    args.add_option("base", "N", "BASE_DATA index taught as the workbench frame", "1");
    args.add_option("tool", "N", "TOOL_DATA index of the camera tool", "1");
    if (!args.parse(argc, argv)) return kExitOk;
    if (args.positionals().front() != "krl")
      throw UsageError("unknown export format '" + args.positionals().front() + "' (krl)");
    if (!args.has("trajectory") || !args.has("output")) throw UsageError("need --trajectory FILE.csv and -o PATH.src");

    // A followed trajectory may hold tiny or repeated steps and points outside the
    // drawn area: only the format, finite values and at least 2 points are required.
    task::PathLimits limits;
    limits.min_spacing_m = 0.0;
    limits.max_spacing_m = 1e9;
    limits.area_min_m = {-1e3, -1e3};
    limits.area_max_m = {1e3, 1e3};
    const task::Path trajectory = task::load_path_csv(args.get("trajectory"), limits);

    gateway::KrlExportOptions options;
    options.program_name = args.get("name");
    options.speed_m_s = args.get_double("speed");
    options.smoothing_weight = args.get_double("smooth");
    options.resample_spacing_m = args.get_double("resample");
    options.tool_height_mm = args.get_double("z-mm");
    options.base_index = static_cast<int>(args.get_int("base"));
    options.tool_index = static_cast<int>(args.get_int("tool"));
    options.source = args.get("trajectory");
    std::string program;
    try {
      program = gateway::krl_program(trajectory, options);
    } catch (const std::invalid_argument& e) {
      throw UsageError(e.what());
    }
    std::ofstream out(args.get("output"));
    out << program;
    out.close();
    if (!out) throw InputError("cannot write '" + args.get("output") + "'");
    std::printf("vpf export: %s written (%zu LIN moves at %.2f m/s)\n", args.get("output").c_str(),
                trajectory.waypoints_m.size() - 1, options.speed_m_s);
    return kExitOk;
  });
}
