#pragma once
// Several hosts on one machine, for tests of vpf across a network: each host is a network
// namespace whose one interface (eth0, a veth) hangs on a bridge that lives in a namespace
// of its own, so the machine's own network is never touched and every address exists only
// inside them. Each host also has a private /dev/shm (a folder of the machine's /dev/shm,
// bind-mounted over /dev/shm in a mount namespace of each of its processes): processes on
// one host may share memory, but between hosts nothing but UDP crosses.
// Programs run there with the opt-in network profile (VPF_DDS_PROFILE=vpf_network).
// Needs root; tests call GTEST_SKIP() with unavailable_reason() elsewhere.

#include <chrono>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "tests/integration/child_process.h"

namespace vpf::testing {

class EmulatedHosts {
 public:
  // Empty when hosts can be made here, else why not (for GTEST_SKIP).
  static std::string unavailable_reason();

  // Hosts 0..count-1 at 10.231.0.1, .2, ... Throws std::runtime_error naming the failed
  // command. Namespaces left by a test process that died are removed first.
  explicit EmulatedHosts(size_t count);
  ~EmulatedHosts();  // removes the namespaces and the hosts' /dev/shm folders
  EmulatedHosts(const EmulatedHosts&) = delete;
  EmulatedHosts& operator=(const EmulatedHosts&) = delete;

  size_t size() const { return hosts_.size(); }
  std::string address(size_t host) const;
  const std::string& namespace_name(size_t host) const { return hosts_.at(host); }

  // `program` (a name in VPF_BIN_DIR or an absolute path) with `args`, on `host`; the extra
  // environment variables ("NAME=VALUE") come after VPF_DDS_PROFILE=vpf_network.
  std::unique_ptr<ChildProcess> start(size_t host, const std::string& program, const std::vector<std::string>& args,
                                      const std::vector<std::string>& environment = {}) const;
  // Runs to the end: the exit code, -1 on timeout.
  int run(size_t host, const std::string& program, const std::vector<std::string>& args, std::string* stderr_text,
          std::chrono::milliseconds timeout = std::chrono::seconds(60)) const;

  // A partition: the host's link goes down (false) or comes back (true).
  void set_link_up(size_t host, bool up) const;
  // Multicast cannot leave the host (no route, and nftables drops it; needs nftables):
  // a network that blocks multicast, as many company networks and clouds do.
  void block_multicast(size_t host) const;
  // Random loss of every packet the host receives (nftables in its namespace); 0 removes it.
  void drop_received_percent(size_t host, int percent) const;
  // Packets dropped so far by drop_received_percent on that host.
  uint64_t dropped_received(size_t host) const;

 private:
  std::vector<std::string> command_prefix(size_t host) const;
  void tear_down();
  std::string prefix_;  // of every namespace and folder of this set
  std::string bridge_;  // the bridge's namespace
  std::vector<std::string> hosts_;
  std::vector<std::string> shm_dirs_;
};

}  // namespace vpf::testing
