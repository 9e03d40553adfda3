#include "tests/integration/emulated_hosts.h"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

namespace vpf::testing {
namespace {

namespace fs = std::filesystem;

constexpr const char* kIp = "/usr/sbin/ip";
constexpr const char* kUnshare = "/usr/bin/unshare";
constexpr const char* kNft = "/usr/sbin/nft";
constexpr const char* kNamePrefix = "vpfh";  // vpfh<pid>x<set>... : the test process that owns it

// Runs a shell command; throws with its output when it fails (a fixture that half works
// would turn into a confusing test failure much later).
std::string shell(const std::string& command) {
  std::string output;
  std::FILE* pipe = ::popen((command + " 2>&1").c_str(), "r");
  if (pipe == nullptr) throw std::runtime_error("emulated hosts: could not run: " + command);
  char buffer[4096];
  for (size_t n; (n = std::fread(buffer, 1, sizeof(buffer), pipe)) > 0;) output.append(buffer, n);
  const int status = ::pclose(pipe);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
    throw std::runtime_error("emulated hosts: '" + command + "' failed: " + output);
  return output;
}

void shell_quietly(const std::string& command) {
  try {
    shell(command);
  } catch (const std::exception&) {
  }
}

// The owner's pid from a name made by this fixture, or -1.
long owner_pid(const std::string& name) {
  if (name.rfind(kNamePrefix, 0) != 0) return -1;
  const size_t end = name.find('x');
  if (end == std::string::npos) return -1;
  try {
    return std::stol(name.substr(std::string(kNamePrefix).size(), end - std::string(kNamePrefix).size()));
  } catch (const std::exception&) {
    return -1;
  }
}

// A crashed test leaves its namespaces behind; they hold nothing another test needs.
void remove_leftovers() {
  const fs::path netns = "/run/netns";
  std::error_code ignored;
  if (fs::exists(netns, ignored))
    for (const auto& entry : fs::directory_iterator(netns, ignored)) {
      const std::string name = entry.path().filename().string();
      const long pid = owner_pid(name);
      if (pid > 0 && ::kill(static_cast<pid_t>(pid), 0) != 0) shell_quietly(std::string(kIp) + " netns del " + name);
    }
  for (const auto& entry : fs::directory_iterator("/dev/shm", ignored)) {
    const long pid = owner_pid(entry.path().filename().string());
    if (pid > 0 && ::kill(static_cast<pid_t>(pid), 0) != 0) fs::remove_all(entry.path(), ignored);
  }
}

}  // namespace

std::string EmulatedHosts::unavailable_reason() {
  if (::geteuid() != 0) return "emulated hosts need root (network namespaces); CI runs as root";
  for (const char* tool : {kIp, kUnshare})
    if (!fs::exists(tool)) return std::string("emulated hosts need ") + tool;
  return {};
}

EmulatedHosts::EmulatedHosts(size_t count) {
  static std::atomic<int> sets{0};
  prefix_ = std::string(kNamePrefix) + std::to_string(::getpid()) + "x" + std::to_string(sets++);
  remove_leftovers();
  bridge_ = prefix_ + "br";
  try {
    shell(std::string(kIp) + " netns add " + bridge_);
    const std::string in_bridge = std::string(kIp) + " -n " + bridge_ + " ";
    // No multicast snooping: DDS discovery is multicast, and the bridge must flood it.
    shell(in_bridge + "link add br0 type bridge mcast_snooping 0");
    shell(in_bridge + "link set br0 up");
    for (size_t i = 0; i < count; ++i) {
      const std::string host = prefix_ + "h" + std::to_string(i);
      shell(std::string(kIp) + " netns add " + host);
      hosts_.push_back(host);
      const std::string in_host = std::string(kIp) + " -n " + host + " ";
      const std::string port = "p" + std::to_string(i);
      shell(in_bridge + "link add " + port + " type veth peer name eth0 netns " + host);
      shell(in_bridge + "link set " + port + " master br0 up");
      shell(in_host + "addr add " + address(i) + "/24 dev eth0");
      shell(in_host + "link set eth0 up");
      shell(in_host + "link set lo up");
      // Discovery's multicast goes out of eth0 (there is no default route in a namespace).
      shell(in_host + "route add 224.0.0.0/4 dev eth0");
      const fs::path shm = fs::path("/dev/shm") / (prefix_ + "h" + std::to_string(i));
      fs::create_directories(shm);
      fs::permissions(shm, fs::perms::all | fs::perms::sticky_bit);
      shm_dirs_.push_back(shm.string());
    }
  } catch (...) {
    tear_down();
    throw;
  }
}

EmulatedHosts::~EmulatedHosts() { tear_down(); }

void EmulatedHosts::tear_down() {
  for (const auto& host : hosts_) shell_quietly(std::string(kIp) + " netns del " + host);
  if (!bridge_.empty()) shell_quietly(std::string(kIp) + " netns del " + bridge_);
  std::error_code ignored;
  for (const auto& dir : shm_dirs_) fs::remove_all(dir, ignored);
  hosts_.clear();
  shm_dirs_.clear();
  bridge_.clear();
}

std::string EmulatedHosts::address(size_t host) const { return "10.231.0." + std::to_string(host + 1); }

// ip netns exec enters the host's network; unshare gives the process a mount namespace of
// its own in which the host's folder is bind-mounted over /dev/shm; then exec, so that the
// pid the test holds (and signals) is the program's.
std::vector<std::string> EmulatedHosts::command_prefix(size_t host) const {
  return {"netns",
          "exec",
          hosts_.at(host),
          kUnshare,
          "--mount",
          "--propagation",
          "private",
          "/bin/sh",
          "-c",
          "mount --bind \"$1\" /dev/shm && shift && exec \"$@\"",
          "vpf-host",
          shm_dirs_.at(host),
          "/usr/bin/env",
          "VPF_DDS_PROFILE=vpf_network"};
}

std::unique_ptr<ChildProcess> EmulatedHosts::start(size_t host, const std::string& program,
                                                   const std::vector<std::string>& args,
                                                   const std::vector<std::string>& environment) const {
  std::vector<std::string> all = command_prefix(host);
  all.insert(all.end(), environment.begin(), environment.end());
  all.push_back(program.front() == '/' ? program : std::string(VPF_BIN_DIR) + "/" + program);
  all.insert(all.end(), args.begin(), args.end());
  return std::make_unique<ChildProcess>(kIp, all);
}

int EmulatedHosts::run(size_t host, const std::string& program, const std::vector<std::string>& args,
                       std::string* stderr_text, std::chrono::milliseconds timeout) const {
  auto child = start(host, program, args);
  const int code = child->wait(timeout);
  if (stderr_text) *stderr_text = child->stderr_text();
  return code;
}

void EmulatedHosts::set_link_up(size_t host, bool up) const {
  shell(std::string(kIp) + " -n " + hosts_.at(host) + " link set eth0 " + (up ? "up" : "down"));
  if (up) shell_quietly(std::string(kIp) + " -n " + hosts_.at(host) + " route add 224.0.0.0/4 dev eth0");
}

void EmulatedHosts::block_multicast(size_t host) const {
  // Without the route alone Fast DDS still sends it: it picks the interface itself.
  if (!fs::exists(kNft))
    throw std::runtime_error("emulated hosts: blocking multicast needs nftables (apt-get install nftables)");
  shell(std::string(kIp) + " -n " + hosts_.at(host) + " route del 224.0.0.0/4 dev eth0");
  const std::string in_host = std::string(kIp) + " netns exec " + hosts_.at(host) + " " + kNft + " ";
  shell(in_host + "add table inet vpf_multicast");
  shell(in_host + "'add chain inet vpf_multicast output { type filter hook output priority 0; }'");
  shell(in_host + "add rule inet vpf_multicast output oifname eth0 ip daddr 224.0.0.0/4 drop");
}

void EmulatedHosts::drop_received_percent(size_t host, int percent) const {
  if (!fs::exists(kNft))
    throw std::runtime_error("emulated hosts: packet loss needs nftables (apt-get install nftables)");
  const std::string in_host = std::string(kIp) + " netns exec " + hosts_.at(host) + " " + kNft + " ";
  shell_quietly(in_host + "delete table inet vpf_loss");
  if (percent <= 0) return;
  shell(in_host + "add table inet vpf_loss");
  shell(in_host + "'add chain inet vpf_loss input { type filter hook input priority 0; }'");
  shell(in_host + "add rule inet vpf_loss input iifname eth0 numgen random mod 100 '<' " + std::to_string(percent) +
        " counter drop");
}

uint64_t EmulatedHosts::dropped_received(size_t host) const {
  const std::string listing =
      shell(std::string(kIp) + " netns exec " + hosts_.at(host) + " " + kNft + " list table inet vpf_loss");
  const size_t at = listing.find("packets ");
  return at == std::string::npos ? 0 : std::stoull(listing.substr(at + 8));
}

}  // namespace vpf::testing
