#include "pipeline/child_processes.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <thread>

#include "pipeline/errors.h"

namespace vpf {

std::string own_bin_dir() {
  std::error_code error;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", error);
  return error ? std::filesystem::current_path().string() : self.parent_path().string();
}
namespace {

std::string quoted(const std::string& arg) {
  if (!arg.empty() && arg.find_first_of(" \t'\"$\\") == std::string::npos) return arg;
  std::string out = "'";
  for (char c : arg) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

}  // namespace

ChildProcesses::ChildProcesses(std::string bin_dir, std::string log_dir)
    : bin_dir_(std::move(bin_dir)), log_dir_(std::move(log_dir)) {}

ChildProcesses::~ChildProcesses() { stop_all(5.0); }

ChildProcesses::Handle ChildProcesses::start(const std::string& name, const std::string& program,
                                             const std::vector<std::string>& args, const std::string& stdout_file) {
  const std::string path = bin_dir_ + "/" + program;
  if (access(path.c_str(), X_OK) != 0)
    throw InputError("cannot run '" + path + "': " + std::strerror(errno) + " (is it built?)");
  Child child;
  child.name = name;
  child.log_file = log_dir_ + "/" + name + ".log";
  child.command_line = program;
  for (const std::string& arg : args) child.command_line += " " + quoted(arg);
  std::ofstream(child.log_file, std::ios::app) << "$ " << child.command_line << "\n";

  // Everything the child needs is prepared before fork: after it only async-signal-safe calls.
  std::vector<std::string> argv_text = {path};
  argv_text.insert(argv_text.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& arg : argv_text) argv.push_back(arg.data());
  argv.push_back(nullptr);
  const int log_fd = open(child.log_file.c_str(), O_WRONLY | O_APPEND | O_CLOEXEC);
  const int out_fd =
      stdout_file.empty() ? -1 : open(stdout_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (log_fd < 0 || (!stdout_file.empty() && out_fd < 0))
    throw InputError("cannot write the log of " + name + " ('" + (log_fd < 0 ? child.log_file : stdout_file) + "')");
  const pid_t parent = getpid();
  const pid_t pid = fork();
  if (pid < 0) throw InputError("cannot start " + program + ": fork failed: " + std::strerror(errno));
  if (pid == 0) {
    setpgid(0, 0);                     // Ctrl-C in the terminal goes to the demo only
    prctl(PR_SET_PDEATHSIG, SIGTERM);  // the demo killed -> its children end too
    if (getppid() != parent) _exit(127);
    dup2(out_fd >= 0 ? out_fd : log_fd, STDOUT_FILENO);
    dup2(log_fd, STDERR_FILENO);
    const int null_fd = open("/dev/null", O_RDONLY);
    if (null_fd >= 0) dup2(null_fd, STDIN_FILENO);
    execv(path.c_str(), argv.data());
    _exit(127);
  }
  close(log_fd);
  if (out_fd >= 0) close(out_fd);
  child.pid = pid;
  children_.push_back(child);
  return static_cast<Handle>(children_.size() - 1);
}

bool ChildProcesses::running(Handle h) {
  Child& child = children_.at(h);
  if (child.ended) return false;
  int status = 0;
  const pid_t r = waitpid(child.pid, &status, WNOHANG);
  if (r == 0) return true;
  child.ended = true;
  child.exit_code = r < 0 ? -1 : WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  return false;
}

int ChildProcesses::exit_code(Handle h) const { return children_.at(h).exit_code; }

void ChildProcesses::interrupt(Handle h) {
  if (running(h)) kill(children_[h].pid, SIGINT);
}

int ChildProcesses::stop(Handle h, double grace_s) {
  interrupt(h);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(grace_s);
  while (running(h) && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  if (running(h)) {
    kill(children_[h].pid, SIGKILL);
    while (running(h)) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return exit_code(h);
}

void ChildProcesses::stop_all(double grace_s) {
  for (Handle h = static_cast<Handle>(children_.size()) - 1; h >= 0; --h) interrupt(h);
  for (Handle h = static_cast<Handle>(children_.size()) - 1; h >= 0; --h) stop(h, grace_s);
}

std::string last_line_of(const std::string& file, const std::string& needle) {
  std::ifstream in(file);
  std::string line, last;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (!line.empty() && (needle.empty() || line.find(needle) != std::string::npos)) last = line;
  }
  return last;
}

}  // namespace vpf
