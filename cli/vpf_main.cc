// `vpf`: the umbrella command. `vpf NAME ARGS...` runs the executable `vpf-NAME`
// that sits beside it (git-style), so each component stays a small binary and a
// robot PC can ship only the ones it needs.

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "pipeline/version.h"

namespace fs = std::filesystem;

namespace {

struct KnownCommand {
  const char* name;
  const char* summary;
};

// Commands this project defines; those not built in this tree are listed as such.
constexpr KnownCommand kCommands[] = {
    {"sim", "Bullet simulation: publish expert episodes or serve as an RL environment"},
    {"farm", "a sim farm: N `vpf sim --mode env` with consecutive env ids, for PPO over several envs"},
    {"monitor", "live view of every vpf topic (rates, losses, rewards); --json for scripts"},
    {"record", "record topics to an MCAP file"},
    {"replay", "play an MCAP recording back onto DDS"},
    {"bag", "inspect or recover MCAP recordings"},
    {"bridge", "serve the live topics to Foxglove (WebSocket, ws://HOST:8765): camera, TCP pose, every topic"},
    {"train", "supervised, PPO and hybrid training from DDS streams"},
    {"eval", "evaluate a policy closed loop (Table IV statistics)"},
    {"demo", "the whole method end to end: collect, SL-only vs hybrid, evaluate, Table IV"},
    {"gateway", "KUKA RSI <-> DDS bridge for the robot PC"},
    {"export", "export a trajectory for the real robot (krl: a KRL program of LIN moves)"},
    {"rsi-emulator", "a simulated KUKA controller speaking RSI, to dry-run the gateway without a robot"},
};

fs::path own_directory() {
  std::error_code error;
  fs::path self = fs::read_symlink("/proc/self/exe", error);
  return error ? fs::current_path() : self.parent_path();
}

void print_help(const fs::path& dir) {
  std::printf("usage: vpf <command> [options]   (vpf <command> -h for its options; vpf --version)\n\ncommands:\n");
  for (const auto& command : kCommands) {
    bool built = fs::exists(dir / (std::string("vpf-") + command.name));
    std::printf("  %-10s %s%s\n", command.name, command.summary, built ? "" : "  [not built]");
  }
  std::printf("\noptions:\n  -h, --help     this list\n  --version      the version and git revision\n");
  std::printf(
      "\nDDS: every command that joins DDS (all but bag, export and rsi-emulator) takes --domain N (or\n"
      "VPF_DOMAIN) and --dds-profile NAME. Most take --config FILE (options from a file; --print-config).\n");
}

}  // namespace

int main(int argc, char** argv) {
  const fs::path dir = own_directory();
  if (argc < 2 || !std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h") || !std::strcmp(argv[1], "help")) {
    print_help(dir);
    return argc < 2 ? 2 : 0;
  }
  if (!std::strcmp(argv[1], "--version")) {
    std::printf("%s\n", vpf::vpf_version_text().c_str());
    return 0;
  }
  const std::string name = argv[1];
  const fs::path target = dir / ("vpf-" + name);
  if (name.empty() || name[0] == '-' || name.find('/') != std::string::npos || !fs::exists(target)) {
    const bool known =
        std::any_of(std::begin(kCommands), std::end(kCommands), [&](const KnownCommand& c) { return name == c.name; });
    std::fprintf(stderr, "vpf: %s '%s' (see 'vpf --help')\n",
                 known ? "command not built in this tree:" : "unknown command", name.c_str());
    return 2;
  }
  std::vector<char*> child_args;
  std::string program = target.string();
  child_args.push_back(program.data());
  for (int i = 2; i < argc; ++i) child_args.push_back(argv[i]);
  child_args.push_back(nullptr);
  execv(program.c_str(), child_args.data());
  std::fprintf(stderr, "vpf: could not run %s: %s\n", program.c_str(), std::strerror(errno));
  return 1;
}
