#pragma once
// Runs a vpf executable as a separate process for integration tests: real
// processes, real DDS between them. stdout and stderr go to files the test reads.

#include <sys/types.h>

#include <chrono>
#include <string>
#include <vector>

namespace vpf::testing {

class ChildProcess {
 public:
  // `program` is a file name in VPF_BIN_DIR (e.g. "vpf-sim") or an absolute path. The child is
  // killed when the thread that started it ends (PR_SET_PDEATHSIG): start it from the test.
  ChildProcess(const std::string& program, const std::vector<std::string>& args);
  ~ChildProcess();  // kills the process if it still runs
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  // Exit code, or -1 if it did not end within `timeout` (it is then killed), or
  // 128 + signal if a signal ended it.
  int wait(std::chrono::milliseconds timeout);
  void signal(int signal_number);
  bool running();
  std::string stdout_text() const;
  std::string stderr_text() const;
  // Waits until its stdout (or stderr) holds `text`: false when it exits first or the time is up.
  bool wait_for_stdout(const std::string& text, std::chrono::milliseconds timeout);
  bool wait_for_stderr(const std::string& text, std::chrono::milliseconds timeout);

 private:
  pid_t pid_ = -1;
  int exit_code_ = -1;
  bool finished_ = false;
  std::string stdout_file_, stderr_file_;
  bool wait_for_text(const std::string& file, const std::string& text, std::chrono::milliseconds timeout);
};

// Runs to completion and returns the exit code (-1 on timeout).
int run_to_end(const std::string& program, const std::vector<std::string>& args, std::string* stderr_text = nullptr,
               std::string* stdout_text = nullptr, std::chrono::milliseconds timeout = std::chrono::seconds(60));

}  // namespace vpf::testing
