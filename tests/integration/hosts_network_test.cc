// vpf across hosts, emulated by network namespaces (tests/integration/emulated_hosts.h):
// each host has its own network and its own /dev/shm, so only UDP crosses between them, as
// between machines. Each case runs twice: with multicast discovery (vpf_network as it is)
// and on a network that blocks multicast, through two Fast DDS discovery servers of which
// the first is killed before the sim starts (the second alone must do).
//   - a sim, a reliable monitor and a recorder on three hosts each see every observation;
//   - a replay on one host feeds SL training on another;
//   - and, the control, shared memory alone (the host-only profile) reaches no other host.
// Needs root (CI runs as root): skipped elsewhere. DDS domains: 187 (hosts), 188 (local
// recording), 189 (control); the cases of this file never overlap (one ctest lock).
#include <gtest/gtest.h>

#include <csignal>
#include <filesystem>
#include <optional>
#include <regex>
#include <thread>

#include "pipeline/json.h"
#include "recorder/mcap/testing/mcap_js_checker.h"
#include "tests/integration/emulated_hosts.h"
#include "tests/integration/recording_test_support.h"

namespace vpf::testing {
namespace {

namespace fs = std::filesystem;
using std::chrono::seconds;

constexpr size_t kTestPathSteps = 145;  // one expert episode of the built-in test path
constexpr const char* kDiscoveryServer = "/usr/bin/fast-discovery-server";  // fastdds-tools

enum class Discovery { multicast, servers };
void PrintTo(Discovery d, std::ostream* out) {
  *out << (d == Discovery::multicast ? "multicast" : "discovery servers");
}

std::string discovery_name(const ::testing::TestParamInfo<Discovery>& info) {
  return info.param == Discovery::multicast ? "Multicast" : "DiscoveryServers";
}

// {count, lost} of `topic` in vpf monitor --json (which must parse), or {-1, -1}.
std::pair<long, long> monitor_count(const std::string& json, const std::string& topic) {
  const Json doc = parse_json(json, "vpf monitor --json");
  if (!doc.contains("topics") || !doc["topics"].contains(topic)) return {-1, -1};
  return {doc["topics"][topic]["count"].get<long>(), doc["topics"][topic]["lost"].get<long>()};
}

class SeveralHosts : public ::testing::TestWithParam<Discovery> {
 protected:
  void make_hosts(size_t count) {
    if (const std::string why = EmulatedHosts::unavailable_reason(); !why.empty()) GTEST_SKIP() << why;
    hosts_.emplace(count);
    if (GetParam() == Discovery::multicast) return;
    ASSERT_TRUE(fs::exists(kDiscoveryServer)) << "the discovery server comes with fastdds-tools";
    for (size_t h = 0; h < count; ++h) hosts_->block_multicast(h);
    // Server i is the i-th of the clients' list: ids 0 and 1, on hosts 0 and 1.
    for (size_t id = 0; id < 2; ++id)
      servers_.push_back(hosts_->start(id, kDiscoveryServer, {"-i", std::to_string(id), "-l", hosts_->address(id)}));
    environment_ = {"VPF_DISCOVERY_SERVERS=" + hosts_->address(0) + ":11811," + hosts_->address(1) + ":11811"};
  }
  // Called once the listeners run: from now on only the second server is left.
  void lose_first_server() {
    if (servers_.empty()) return;
    ASSERT_TRUE(servers_[0]->running()) << servers_[0]->stderr_text();
    servers_[0]->signal(SIGKILL);
    servers_[0]->wait(seconds(5));
  }
  std::unique_ptr<ChildProcess> start(size_t host, const std::string& program, const std::vector<std::string>& args) {
    return hosts_->start(host, program, args, environment_);
  }

  std::optional<EmulatedHosts> hosts_;
  std::vector<std::unique_ptr<ChildProcess>> servers_;
  std::vector<std::string> environment_;
};

TEST_P(SeveralHosts, SimMonitorAndRecorderOnThreeHostsEachSeeEveryObservation) {
  make_hosts(3);
  if (IsSkipped() || HasFatalFailure()) return;
  const std::string file = temp_file("three_hosts.mcap");
  auto recorder = start(2, "vpf-record", {"-o", file, "--domain", "187", "--quiet"});
  auto monitor =
      start(1, "vpf-monitor", {"--json", "--reliable", "--episodes", "1", "--duration", "90", "--domain", "187"});
  std::this_thread::sleep_for(seconds(2));  // both have met the servers
  lose_first_server();
  // The sim waits until both observation readers are matched across the bridge.
  auto sim = start(0, "vpf-sim", {"--path", "test", "--wait-subscribers", "2", "--domain", "187", "--quiet"});
  ASSERT_EQ(sim->wait(seconds(60)), 0) << sim->stderr_text();
  ASSERT_EQ(monitor->wait(seconds(60)), 0) << monitor->stderr_text();
  std::this_thread::sleep_for(std::chrono::milliseconds(500));  // the recorder's last flush
  recorder->signal(SIGINT);
  ASSERT_EQ(recorder->wait(seconds(30)), 0) << recorder->stderr_text();

  const std::string json = monitor->stdout_text();
  EXPECT_EQ(monitor_count(json, "vpf/observation"), std::make_pair(long(kTestPathSteps), 0L)) << json;
  EXPECT_EQ(monitor_count(json, "vpf/step_result"), std::make_pair(long(kTestPathSteps), 0L)) << json;

  // The recording passes the checks a local one does: every observation in order, and
  // the format's reference reader (CRCs, index) agrees.
  const auto samples = read_recording(file);
  std::vector<uint64_t> sequences;
  for (const auto& s : samples)
    if (s.topic == "vpf/observation") sequences.push_back(s.sequence);
  ASSERT_EQ(sequences.size(), kTestPathSteps);
  for (size_t i = 1; i < sequences.size(); ++i) EXPECT_EQ(sequences[i], sequences[i - 1] + 1) << "at " << i;
  const std::string checker = mcap::prepare_checker();
  ASSERT_FALSE(checker.empty());
  const mcap::Shell check =
      mcap::run("node '" + checker + "' '" + file + "' --expect-messages " + std::to_string(samples.size()));
  EXPECT_EQ(check.exit_code, 0) << check.output;
  fs::remove(file);
}

TEST_P(SeveralHosts, ReplayOnOneHostFeedsSlTrainingOnAnother) {
  if (!fs::exists(fs::path(VPF_BIN_DIR) / "vpf-train")) GTEST_SKIP() << "built without the trainer (no libtorch)";
  make_hosts(2);
  if (IsSkipped() || HasFatalFailure()) return;
  // Recorded on this machine (shared memory), then replayed from host 0 to host 1.
  const std::string file = temp_file("replay_hosts.mcap");
  {
    ChildProcess local_recorder("vpf-record", {"-o", file, "--domain", "188", "--quiet"});
    std::this_thread::sleep_for(seconds(1));
    ASSERT_EQ(run_to_end("vpf-sim", {"--path", "test", "--domain", "188", "--quiet"}), 0);
    std::this_thread::sleep_for(std::chrono::milliseconds(800));
    local_recorder.signal(SIGINT);
    ASSERT_EQ(local_recorder.wait(seconds(30)), 0) << local_recorder.stderr_text();
  }
  const fs::path out = fs::path(temp_file("replay_hosts_run"));
  fs::remove_all(out);
  auto trainer = start(1, "vpf-train",
                       {"sl", "--domain", "187", "--episodes", "1", "--epochs", "1", "--threads", "2", "--out",
                        out.string(), "--wait-timeout", "60"});
  std::this_thread::sleep_for(seconds(2));
  lose_first_server();
  auto replay = start(0, "vpf-replay", {file, "--max-speed", "--wait-subscribers", "1", "--domain", "187", "--quiet"});
  ASSERT_EQ(replay->wait(seconds(60)), 0) << replay->stderr_text();
  ASSERT_EQ(trainer->wait(seconds(120)), 0) << trainer->stderr_text();
  const std::string err = trainer->stderr_text();
  EXPECT_NE(err.find("collected " + std::to_string(kTestPathSteps) + " pairs"), std::string::npos) << err;
  EXPECT_TRUE(fs::exists(out / "actor_sl_epoch0001.ckpt")) << err;
  fs::remove_all(out);
  fs::remove(file);
}

INSTANTIATE_TEST_SUITE_P(Discovery, SeveralHosts, ::testing::Values(Discovery::multicast, Discovery::servers),
                         discovery_name);

// The control: with the host-only profile (shared memory only), nothing reaches another
// host, so the cases above did go over the emulated network.
TEST(SeveralHostsControl, SharedMemoryAloneReachesNoOtherHost) {
  if (const std::string why = EmulatedHosts::unavailable_reason(); !why.empty()) GTEST_SKIP() << why;
  EmulatedHosts hosts(2);
  const std::vector<std::string> local = {"VPF_DDS_PROFILE=vpf_local"};
  auto monitor = hosts.start(1, "vpf-monitor", {"--json", "--duration", "6", "--domain", "189"}, local);
  auto sim = hosts.start(0, "vpf-sim", {"--path", "test", "--wait-timeout", "2", "--domain", "189", "--quiet"}, local);
  EXPECT_EQ(sim->wait(seconds(60)), 0) << sim->stderr_text();
  ASSERT_EQ(monitor->wait(seconds(30)), 0) << monitor->stderr_text();
  const std::string json = monitor->stdout_text();
  EXPECT_LE(monitor_count(json, "vpf/observation").first, 0) << json;  // absent (-1) or zero
}

}  // namespace
}  // namespace vpf::testing
