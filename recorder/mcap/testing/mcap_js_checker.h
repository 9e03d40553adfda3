#pragma once
// The independent MCAP check for tests: tests/mcap_js/check_mcap.mjs runs @mcap/core,
// the format's reference TypeScript reader, over a file. prepare_checker() installs its
// npm packages once per build tree (<build>/mcap_js) and returns the script's path, or
// records a test failure (never a skip) when node or npm are missing.
#include <fcntl.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace vpf::mcap {

namespace fs = std::filesystem;

struct Shell {
  int exit_code;
  std::string output;
};

inline Shell run(const std::string& command) {
  Shell r{-1, {}};
  std::FILE* pipe = ::popen((command + " 2>&1").c_str(), "r");
  if (pipe == nullptr) return r;
  char buffer[4096];
  size_t n;
  while ((n = std::fread(buffer, 1, sizeof(buffer), pipe)) > 0) r.output.append(buffer, n);
  int status = ::pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

inline std::string slurp(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// <build>/mcap_js: beside bin/, where CMake puts the test executables.
inline fs::path js_dir() {
  fs::path exe_dir = fs::read_symlink("/proc/self/exe").parent_path();
  fs::path build = exe_dir.filename() == "bin" ? exe_dir.parent_path() : exe_dir;
  return build / "mcap_js";
}

// Copies tests/mcap_js into the build tree and runs `npm install` there, once: a lock file
// serialises parallel test processes, a marker holding the lock file's text skips reinstalls.
inline std::string prepare_checker() {
  const fs::path source = fs::path(VPF_SOURCE_DIR) / "tests" / "mcap_js";
  const fs::path dir = js_dir();
  fs::create_directories(dir);
  Shell node = run("node --version");
  Shell npm = run("npm --version");
  if (node.exit_code != 0 || npm.exit_code != 0) {
    ADD_FAILURE() << "node and npm are needed for the independent MCAP check (Debian: "
                     "apt-get install nodejs npm); node said: "
                  << node.output << " npm said: " << npm.output;
    return {};
  }
  int lock = ::open((dir.string() + ".lock").c_str(), O_CREAT | O_RDWR | O_CLOEXEC, 0644);
  EXPECT_GE(lock, 0);
  ::flock(lock, LOCK_EX);
  // Another test process may be running node over these files right now (outside the
  // lock): a file is replaced only when it changed, and then whole (copy, then rename), so
  // node never reads a half-written package.json.
  for (const char* name :
       {"package.json", "package-lock.json", "check_mcap.mjs", "check_bridge.mjs", "summarised.mjs"}) {
    if (fs::exists(dir / name) && slurp(dir / name) == slurp(source / name)) continue;
    const fs::path partial = dir / (std::string(name) + ".partial");
    fs::copy_file(source / name, partial, fs::copy_options::overwrite_existing);
    fs::rename(partial, dir / name);
  }
  const std::string wanted = slurp(source / "package-lock.json");
  const fs::path marker = dir / "installed.marker";
  std::string failure;
  if (!fs::exists(dir / "node_modules") || slurp(marker) != wanted) {
    Shell install = run("npm install --prefix '" + dir.string() + "' --no-audit --no-fund");
    if (install.exit_code == 0) {
      std::ofstream(marker, std::ios::binary) << wanted;
    } else {
      failure = "npm install in " + dir.string() + " failed:\n" + install.output;
    }
  }
  ::flock(lock, LOCK_UN);
  ::close(lock);
  if (!failure.empty()) {
    ADD_FAILURE() << failure;
    return {};
  }
  return (dir / "check_mcap.mjs").string();
}

}  // namespace vpf::mcap
