// Hard real time under load: 10 000 RSI cycles at 4 ms between the controller emulator and
// the real gateway process while another process floods DDS (same domain) with camera-size
// observations. Every reply must carry the right IPOC. Runs alone (RUN_SERIAL): the two
// cores of a CI machine are shared with the rest of the suite otherwise. DDS domain 156.
#include <gtest/gtest.h>

#include <csignal>

#include "tests/integration/gateway_test_support.h"

namespace vpf::testing {
namespace {

TEST(GatewayTiming, TenThousandCyclesAnsweredOnTimeWhileDdsIsFlooded) {
  const int port = 49656;
  const uint32_t domain = 156;
  const std::string summary = gateway_temp_file("timing.json");
  auto gateway = start_gateway(write_gateway_config("timing", port, "  realtime_priority: 60\n"), domain, summary);
  // ~20 k observations/s (240 MB/s) through shared memory for longer than the 40 s below: a
  // quiet host delivered 2 M in under 40 s, so 10 M (the flood is killed once the cycles end).
  ChildProcess flood("vpf_bench_observation_delivery", {"--role", "pair", "--profile", "stream", "--count", "10000000",
                                                        "--domain", std::to_string(domain)});
  std::this_thread::sleep_for(std::chrono::seconds(1));
  ASSERT_TRUE(flood.running()) << flood.stderr_text();

  const double stolen_before_ms = stolen_cpu_ms();
  const gateway::EmulatorStats stats = EmulatorThread(emulator_for(port), 10000).join();
  const double stolen_during_ms = stolen_cpu_ms() - stolen_before_ms;
  const bool flood_lasted = flood.running();
  flood.signal(SIGKILL);
  gateway->signal(SIGTERM);
  ASSERT_EQ(gateway->wait(std::chrono::seconds(10)), 0) << gateway->stderr_text();
  const bool realtime =
      gateway->stderr_text().find("SCHED_FIFO") == std::string::npos && stats.scheduling_warning.empty();
  std::printf("10000 cycles: late %llu, p50 %.0f us, p99 %.0f us, max %.0f us (%s); %.0f ms stolen by the host\n",
              static_cast<unsigned long long>(stats.late), stats.latency_p50_us, stats.latency_p99_us,
              stats.latency_max_us, realtime ? "SCHED_FIFO" : "no real-time priority available", stolen_during_ms);

  EXPECT_TRUE(flood_lasted) << "the DDS load ended before the cycles did";
  EXPECT_EQ(stats.cycles, 10000u);
  EXPECT_EQ(stats.wrong_ipoc, 0u);
  EXPECT_EQ(stats.bad_replies, 0u);
  EXPECT_LE(stats.stale_replies, stats.late);  // a late reply shows up as stale next cycle
  EXPECT_FALSE(stats.stopped_by_timeout);
  EXPECT_EQ(summary_value(read_text(summary), "answered"), 10000);
  // Even with SCHED_FIFO on both sides, a virtual machine's host can stall a vCPU for
  // milliseconds (seen here: 0-27 late of 10 000 with two compilers and the flood on two
  // vCPUs; a bare UDP echo thread had 6-76 late of 15 000 on an idle one). A robot PC with
  // an isolated core does not; this shared one gets 0.3 %. Time the host visibly took from
  // the vCPUs (steal) is not the gateway's: every 4 ms of it may cost a cycle (a session with
  // the host busy saw 591-980 late, and ~20 % steal). bench/gateway_latency measures the
  // distribution against a bare UDP echo.
  const double allowed_late = (realtime ? 30.0 : 100.0) + stolen_during_ms / 4.0;
  EXPECT_LE(static_cast<double>(stats.late), allowed_late) << stolen_during_ms << " ms stolen by the host";
}

}  // namespace
}  // namespace vpf::testing
