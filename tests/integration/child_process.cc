#include "tests/integration/child_process.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <thread>

extern char** environ;

namespace vpf::testing {
namespace {

std::string read_file(const std::string& file) {
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

std::string temp_name(const std::string& program, const char* stream) {
  static std::atomic<int> counter{0};
  const std::string base = program.substr(program.find_last_of('/') + 1);
  return "/tmp/vpf_test_" + std::to_string(getpid()) + "_" + std::to_string(counter++) + "_" + base + "." + stream;
}

}  // namespace

ChildProcess::ChildProcess(const std::string& program, const std::vector<std::string>& args) {
  const std::string path = program.front() == '/' ? program : std::string(VPF_BIN_DIR) + "/" + program;
  stdout_file_ = temp_name(program, "out");
  stderr_file_ = temp_name(program, "err");
  std::vector<std::string> all{path};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : all) argv.push_back(a.data());
  argv.push_back(nullptr);

  // fork + exec rather than posix_spawn, for PR_SET_PDEATHSIG: a test killed by ctest's
  // timeout (or by hand) takes its programs with it instead of leaving them on its DDS domain,
  // where they would talk to the next run. Everything is prepared before fork: after it only
  // async-signal-safe calls.
  if (access(path.c_str(), X_OK) != 0) throw std::runtime_error("could not start " + path);
  const int out_fd = open(stdout_file_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  const int err_fd = open(stderr_file_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (out_fd < 0 || err_fd < 0) throw std::runtime_error("could not create the output files of " + path);
  const pid_t parent = getpid();
  pid_ = fork();
  if (pid_ == 0) {
    prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (getppid() != parent) _exit(127);  // the test died before prctl
    dup2(out_fd, STDOUT_FILENO);
    dup2(err_fd, STDERR_FILENO);
    execve(path.c_str(), argv.data(), environ);
    _exit(127);
  }
  close(out_fd);
  close(err_fd);
  if (pid_ < 0) throw std::runtime_error("could not start " + path + " (fork failed)");
}

ChildProcess::~ChildProcess() {
  if (running()) {
    kill(pid_, SIGKILL);
    wait(std::chrono::seconds(5));
  }
  unlink(stdout_file_.c_str());
  unlink(stderr_file_.c_str());
}

bool ChildProcess::running() {
  if (finished_ || pid_ <= 0) return false;
  int status = 0;
  if (waitpid(pid_, &status, WNOHANG) == pid_) {
    finished_ = true;
    exit_code_ = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    return false;
  }
  return true;
}

int ChildProcess::wait(std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (running()) {
    if (std::chrono::steady_clock::now() > deadline) {
      kill(pid_, SIGKILL);
      int status = 0;
      waitpid(pid_, &status, 0);
      finished_ = true;
      exit_code_ = -1;
      return -1;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return exit_code_;
}

void ChildProcess::signal(int signal_number) {
  if (running()) kill(pid_, signal_number);
}

std::string ChildProcess::stdout_text() const { return read_file(stdout_file_); }
std::string ChildProcess::stderr_text() const { return read_file(stderr_file_); }

bool ChildProcess::wait_for_text(const std::string& file, const std::string& text, std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (read_file(file).find(text) == std::string::npos) {
    if (!running() || std::chrono::steady_clock::now() > deadline)
      return read_file(file).find(text) != std::string::npos;
    std::this_thread::sleep_for(std::chrono::milliseconds(25));
  }
  return true;
}

bool ChildProcess::wait_for_stdout(const std::string& text, std::chrono::milliseconds timeout) {
  return wait_for_text(stdout_file_, text, timeout);
}
bool ChildProcess::wait_for_stderr(const std::string& text, std::chrono::milliseconds timeout) {
  return wait_for_text(stderr_file_, text, timeout);
}

int run_to_end(const std::string& program, const std::vector<std::string>& args, std::string* stderr_text,
               std::string* stdout_text, std::chrono::milliseconds timeout) {
  ChildProcess child(program, args);
  const int code = child.wait(timeout);
  if (stderr_text) *stderr_text = child.stderr_text();
  if (stdout_text) *stdout_text = child.stdout_text();
  return code;
}

}  // namespace vpf::testing
