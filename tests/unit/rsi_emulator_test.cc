// The emulator against a tiny echo gateway built from the parser, the limiter and the
// formatter, over loopback UDP. Assertions are on counts, never on latency figures.
#include <gtest/gtest.h>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <cmath>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

#include "robot_gateway/rsi/motion_limiter.h"
#include "robot_gateway/rsi/rsi_emulator.h"
#include "robot_gateway/rsi/rsi_message.h"

namespace vpf::gateway {
namespace {

// Answers every valid <Rob> with the limiter's correction, unless `skip(ipoc)` says not to.
class EchoGateway {
 public:
  explicit EchoGateway(std::function<bool(std::uint64_t)> skip = {}) : skip_(std::move(skip)) {
    fd_ = socket(AF_INET, SOCK_DGRAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    EXPECT_EQ(bind(fd_, reinterpret_cast<sockaddr*>(&a), sizeof a), 0);
    socklen_t len = sizeof a;
    getsockname(fd_, reinterpret_cast<sockaddr*>(&a), &len);
    port_ = ntohs(a.sin_port);
    thread_ = std::thread([this] { loop(); });
  }
  ~EchoGateway() {
    stop_ = true;
    thread_.join();
    close(fd_);
  }
  std::uint16_t port() const { return port_; }
  std::uint64_t rejected() const { return rejected_; }
  // Per valid <Rob> received, in order: its IPOC, RIst x, RSol x and the x correction answered.
  struct Seen {
    std::uint64_t ipoc;
    double actual_x_mm, setpoint_x_mm, answered_x_mm;
  };
  std::vector<Seen> seen() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return seen_;
  }
  MotionLimiter limiter{MotionLimits{}};  // touched only before the emulator runs

 private:
  void loop() {
    std::vector<char> buf(65536);
    RobotFrame frame;
    char reply[kMaxReplyBytes];
    double t = 0;
    while (!stop_) {
      pollfd p{fd_, POLLIN, 0};
      if (poll(&p, 1, 20) <= 0) continue;
      sockaddr_in from{};
      socklen_t len = sizeof from;
      // MSG_TRUNC: n is the real size, so a 60 KB datagram is refused as too large.
      const ssize_t n = recvfrom(fd_, buf.data(), buf.size(), MSG_TRUNC, reinterpret_cast<sockaddr*>(&from), &len);
      if (n <= 0) continue;
      const std::string_view d(buf.data(), std::min<std::size_t>(static_cast<std::size_t>(n), buf.size()));
      if (static_cast<std::size_t>(n) > buf.size() || parse_robot_frame(d, frame) != ParseError::kNone) {
        ++rejected_;
        continue;
      }
      const Correction c = limiter.step(frame, t);
      t += 0.004;
      if (skip_ && skip_(frame.ipoc)) continue;
      {
        std::lock_guard<std::mutex> lock(mutex_);
        seen_.push_back({frame.ipoc, frame.actual.x_mm, frame.setpoint ? frame.setpoint->x_mm : NAN, c.x_mm});
      }
      const std::size_t m = format_sensor_reply(c, frame.ipoc_text, "ImFree", reply, sizeof reply);
      sendto(fd_, reply, m, 0, reinterpret_cast<sockaddr*>(&from), len);
    }
  }
  std::function<bool(std::uint64_t)> skip_;
  int fd_ = -1;
  std::uint16_t port_ = 0;
  std::atomic<bool> stop_{false};
  std::atomic<std::uint64_t> rejected_{0};
  std::thread thread_;
  mutable std::mutex mutex_;
  std::vector<Seen> seen_;
};

EmulatorConfig config_for(const EchoGateway& g) {
  EmulatorConfig c;
  c.port = g.port();
  return c;
}

TEST(RsiEmulator, TwoThousandCyclesAnsweredWithTheRightIpoc) {
  EchoGateway gateway;
  MotionLimits no_watchdog;
  no_watchdog.watchdog_s = 1e9;
  gateway.limiter = MotionLimiter(no_watchdog);
  gateway.limiter.set_target(0.05, 0.0, 0);
  RsiEmulator emulator(config_for(gateway));
  const EmulatorStats s = emulator.run(2000);
  EXPECT_EQ(s.cycles, 2000u);
  EXPECT_EQ(s.wrong_ipoc, 0u);
  EXPECT_EQ(s.bad_replies, 0u);
  EXPECT_EQ(s.replies + s.late, s.cycles);  // every cycle accounted for
  // Counts, not timing: a 2-core CI machine running other tests beside this one may make
  // a few replies miss their 4 ms cycle (1 run in 5 had 4 of 2000 here); never many.
  EXPECT_LE(s.late, s.cycles / 10);
  EXPECT_FALSE(s.stopped_by_timeout);
  EXPECT_LE(s.max_abs_correction_mm, 0.25 * 0.004 * 1e3 + 1e-6);
  // The corrections moved the simulated TCP; a late reply's correction (at most 1 mm: 0.25 m/s
  // for 4 ms) is not applied, so each late cycle may leave it that much short.
  EXPECT_NEAR(emulator.tcp().x_mm, 550, 1.0 + static_cast<double>(s.late) * 0.25 * 0.004 * 1e3);
  EXPECT_NEAR(emulator.tcp().z_mm, 800, 1e-9);
  std::printf("latency p50 %.0f us, p99 %.0f us, max %.0f us, late %llu\n", s.latency_p50_us, s.latency_p99_us,
              s.latency_max_us, static_cast<unsigned long long>(s.late));
}

// The arm as kr6-rsi models it: a correction answered in cycle k is in RSol from cycle k + 2
// (never earlier; later only if that reply came late and was dropped), and RIst follows RSol
// by the 12 ms first-order lag, cycle by cycle, in every <Rob> the controller sends.
TEST(RsiEmulator, TheArmTakesACorrectionTwoCyclesLaterAndLagsBehindIt) {
  EchoGateway gateway;
  MotionLimits no_watchdog;
  no_watchdog.watchdog_s = 1e9;
  gateway.limiter = MotionLimiter(no_watchdog);
  gateway.limiter.set_target(0.01, 0.0, 0);  // 10 mm along +x
  EmulatorConfig c = config_for(gateway);
  ASSERT_EQ(c.correction_delay_cycles, 2);
  ASSERT_DOUBLE_EQ(c.servo_tau_s, 0.012);
  RsiEmulator emulator(c);
  const EmulatorStats s = emulator.run(150);
  const std::vector<EchoGateway::Seen> seen = gateway.seen();
  ASSERT_GE(seen.size(), 100u);
  const double lag = 1.0 - std::exp(-0.004 / 0.012);
  double answered_mm = 0;  // the sum of corrections answered up to two cycles back
  for (size_t j = 0; j < seen.size(); ++j) {
    ASSERT_EQ(seen[j].ipoc, 1000 + 4 * j) << "frames arrive in order, none lost on loopback";
    if (j >= 2) answered_mm += seen[j - 2].answered_x_mm;
    const double moved_mm = seen[j].setpoint_x_mm - 500.0;
    EXPECT_LE(moved_mm, answered_mm + 1e-3) << "RSol ahead of the answers at frame " << j;
    if (s.late == 0) {
      EXPECT_NEAR(moved_mm, answered_mm, 1e-3) << "frame " << j;
    }
    if (j > 0) {  // RIst: one step of the first-order lag toward this cycle's RSol
      const double expected = seen[j - 1].actual_x_mm + (seen[j].setpoint_x_mm - seen[j - 1].actual_x_mm) * lag;
      EXPECT_NEAR(seen[j].actual_x_mm, expected, 2e-3) << "frame " << j;
    }
  }
  EXPECT_GT(seen[3].setpoint_x_mm, seen[3].actual_x_mm);  // moving: the measured TCP trails
  EXPECT_NEAR(emulator.setpoint().x_mm, 510.0, 1.0 + static_cast<double>(s.late));
  EXPECT_NEAR(emulator.tcp().x_mm, emulator.setpoint().x_mm, 0.01);  // at rest, caught up
}

TEST(RsiEmulator, CountsMissedRepliesAndStopsAfterTheTimeout) {
  // Every 10th cycle unanswered, then silence from cycle 100 on.
  EchoGateway gateway([](std::uint64_t ipoc) {
    const std::uint64_t k = (ipoc - 1000) / 4;
    return k % 10 == 5 || k >= 100;
  });
  EmulatorConfig c = config_for(gateway);
  c.timeout_cycles = 20;
  RsiEmulator emulator(c);
  const EmulatorStats s = emulator.run(1000);
  EXPECT_TRUE(s.stopped_by_timeout);
  // 100 cycles, then 20 missed in a row: 120 (fewer only if load made the last ones late too)
  EXPECT_LE(s.cycles, 120u);
  EXPECT_GE(s.cycles, 100u);
  EXPECT_GE(s.late, 30u);  // 10 skipped + the 20 of the silence (+ any the load adds)
  EXPECT_EQ(s.replies + s.late, s.cycles);
  EXPECT_EQ(s.wrong_ipoc, 0u);
}

TEST(RsiEmulator, FuzzModeMalformedDatagramsAreRefusedAndValidOnesStillAnswered) {
  EchoGateway gateway;
  EmulatorConfig c = config_for(gateway);
  c.fuzz = true;
  c.fuzz_every = 2;
  RsiEmulator emulator(c);
  const EmulatorStats s = emulator.run(300);
  EXPECT_EQ(s.fuzz_sent, 150u);
  EXPECT_EQ(s.wrong_ipoc, 0u);
  EXPECT_EQ(s.replies + s.late, s.cycles);
  EXPECT_LE(s.late, s.cycles / 10);  // see above: counts, with room for a loaded machine
  // Give the gateway a moment for the last datagrams, then every fuzz datagram was refused.
  for (int i = 0; i < 100 && gateway.rejected() < s.fuzz_sent; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  EXPECT_EQ(gateway.rejected(), s.fuzz_sent);
  EXPECT_EQ(s.max_abs_correction_mm, 0.0);  // no target: the gateway never moved the TCP
}

}  // namespace
}  // namespace vpf::gateway
