#pragma once
// Child processes of a vpf command (`vpf demo`'s stages, `vpf eval`'s own simulation):
// other vpf executables started with fork/exec from one folder, each writing stdout and
// stderr to its own log file, each in its own process group (so a terminal's Ctrl-C
// reaches only the parent, which then stops them in order) and with a parent-death signal
// (so a killed parent leaves no orphans behind).
// Contract: every child still running when the group is destroyed gets SIGINT, then
// SIGKILL after a grace period. Not thread-safe; one group per command.

#include <sys/types.h>

#include <string>
#include <vector>

namespace vpf {

// The folder of the running executable (where its sibling vpf-* programs are).
std::string own_bin_dir();

class ChildProcesses {
 public:
  using Handle = int;
  // `bin_dir`: where vpf-sim, vpf-train, ... are. Logs go to `log_dir` (must exist).
  ChildProcesses(std::string bin_dir, std::string log_dir);
  ~ChildProcesses();
  ChildProcesses(const ChildProcesses&) = delete;
  ChildProcesses& operator=(const ChildProcesses&) = delete;

  // Starts bin_dir/program with args; its output goes to log_dir/NAME.log (the command
  // line first, as "$ ..."), or stdout alone to `stdout_file` when given. Throws
  // InputError naming the program when it does not exist or cannot be started.
  Handle start(const std::string& name, const std::string& program, const std::vector<std::string>& args,
               const std::string& stdout_file = "");

  bool running(Handle h);         // reaps it when it has ended
  int exit_code(Handle h) const;  // valid once !running(h); 128 + signal when signalled
  void interrupt(Handle h);       // SIGINT: every vpf command stops cleanly on it
  // SIGINT, up to grace_s to end, then SIGKILL. Returns the exit code.
  int stop(Handle h, double grace_s);
  void stop_all(double grace_s);  // every running child, newest first

  const std::string& name(Handle h) const { return children_.at(h).name; }
  const std::string& log_file(Handle h) const { return children_.at(h).log_file; }
  const std::string& command_line(Handle h) const { return children_.at(h).command_line; }

 private:
  struct Child {
    std::string name, log_file, command_line;
    pid_t pid = -1;
    bool ended = false;
    int exit_code = -1;
  };
  std::string bin_dir_, log_dir_;
  std::vector<Child> children_;
};

// The last non-empty line of a (log) file that contains `needle` (any line when empty);
// "" when none. For progress and error messages.
std::string last_line_of(const std::string& file, const std::string& needle = "");

}  // namespace vpf
