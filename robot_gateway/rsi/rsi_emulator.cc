#include "robot_gateway/rsi/rsi_emulator.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <pthread.h>
#include <sched.h>
#include <sys/socket.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <random>
#include <stdexcept>

#include "robot_gateway/rsi/rsi_datagrams.h"

namespace vpf::gateway {
namespace {

constexpr std::int64_t kNsPerS = 1'000'000'000;

std::int64_t now_ns() {
  timespec t{};
  clock_gettime(CLOCK_MONOTONIC, &t);
  return static_cast<std::int64_t>(t.tv_sec) * kNsPerS + t.tv_nsec;
}

timespec to_timespec(std::int64_t ns) {
  return timespec{static_cast<time_t>(ns / kNsPerS), static_cast<long>(ns % kNsPerS)};
}

void sleep_until(std::int64_t deadline_ns) {
  const timespec t = to_timespec(deadline_ns);
  while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &t, nullptr) == EINTR) {
  }
}

// Waits for a datagram until `deadline_ns`; false on timeout.
bool wait_readable(int fd, std::int64_t deadline_ns) {
  for (;;) {
    const std::int64_t left = deadline_ns - now_ns();
    if (left <= 0) return false;
    pollfd p{fd, POLLIN, 0};
    const timespec t = to_timespec(left);
    const int r = ppoll(&p, 1, &t, nullptr);
    if (r > 0) return true;
    if (r == 0 || errno != EINTR) return false;
  }
}

double percentile(std::vector<double>& v, double q) {
  if (v.empty()) return 0;
  const std::size_t k = std::min(v.size() - 1, static_cast<std::size_t>(q * static_cast<double>(v.size())));
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  return v[k];
}

}  // namespace

RsiEmulator::RsiEmulator(EmulatorConfig config)
    : config_(std::move(config)),
      arm_(ArmParams{config_.cycle_s, config_.servo_tau_s, config_.correction_delay_cycles}) {
  arm_.reset(config_.start_tcp);
  if (!(config_.cycle_s >= 0.001 && config_.cycle_s <= 0.1))
    throw std::invalid_argument("EmulatorConfig: cycle_s in [0.001, 0.1]");
  if (config_.timeout_cycles < 1) throw std::invalid_argument("EmulatorConfig: timeout_cycles >= 1");
  if (config_.fuzz && config_.fuzz_every < 1) throw std::invalid_argument("EmulatorConfig: fuzz_every >= 1");
}

RsiEmulator::~RsiEmulator() {
  if (socket_ >= 0) close(socket_);
}

EmulatorStats RsiEmulator::run(std::uint64_t cycles) {
  if (socket_ < 0) {
    socket_ = socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
    if (socket_ < 0) throw std::runtime_error("RsiEmulator: socket() failed");
    sockaddr_in local{};
    local.sin_family = AF_INET;
    local.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    if (bind(socket_, reinterpret_cast<sockaddr*>(&local), sizeof local) != 0)
      throw std::runtime_error("RsiEmulator: bind failed");
  }
  sockaddr_in gateway{};
  gateway.sin_family = AF_INET;
  gateway.sin_port = htons(config_.port);
  if (inet_pton(AF_INET, config_.gateway_host.c_str(), &gateway.sin_addr) != 1)
    throw std::runtime_error("RsiEmulator: bad gateway_host");

  EmulatorStats stats;
  int old_policy = SCHED_OTHER;
  sched_param old_param{};
  pthread_getschedparam(pthread_self(), &old_policy, &old_param);
  if (config_.realtime_priority > 0) {
    sched_param param{};
    param.sched_priority = config_.realtime_priority;
    if (const int e = pthread_setschedparam(pthread_self(), SCHED_FIFO, &param); e != 0)
      stats.scheduling_warning = std::string("SCHED_FIFO refused: ") + std::strerror(e);
  }
  std::vector<double> latencies_us;
  latencies_us.reserve(cycles);
  std::mt19937_64 rng(config_.seed);
  std::string datagram;
  datagram.reserve(2048);
  std::vector<char> reply_buffer(65536);
  SensorReply reply;
  RobotFrame frame;
  const std::int64_t cycle_ns = std::llround(config_.cycle_s * 1e9);
  const std::uint64_t ipoc_step = std::max<std::uint64_t>(1, std::llround(config_.cycle_s * 1e3));
  const std::int64_t t0 = now_ns() + cycle_ns;
  int missed_in_row = 0;

  for (std::uint64_t k = 0; k < cycles && !stop_requested_; ++k) {
    const std::int64_t deadline = t0 + static_cast<std::int64_t>(k) * cycle_ns;
    sleep_until(deadline);
    arm_.advance();
    frame.ipoc = config_.ipoc_start + k * ipoc_step;
    frame.actual = arm_.measured();
    frame.setpoint = arm_.setpoint();
    frame.delay = static_cast<int>(std::min<std::uint64_t>(stats.late, 1'000'000));
    format_robot_datagram(frame, datagram);
    if (config_.fuzz && k % static_cast<std::uint64_t>(config_.fuzz_every) == 0) {
      const auto kind = static_cast<FuzzKind>(stats.fuzz_sent % kFuzzKindCount);
      const std::string bad = make_fuzz_datagram(kind, datagram, rng);
      sendto(socket_, bad.data(), bad.size(), 0, reinterpret_cast<sockaddr*>(&gateway), sizeof gateway);
      ++stats.fuzz_sent;
    }
    const std::int64_t sent_ns = now_ns();
    sendto(socket_, datagram.data(), datagram.size(), 0, reinterpret_cast<sockaddr*>(&gateway), sizeof gateway);
    ++stats.cycles;

    bool answered = false;
    while (!answered && wait_readable(socket_, deadline + cycle_ns)) {
      const ssize_t n = recv(socket_, reply_buffer.data(), reply_buffer.size(), MSG_DONTWAIT);
      if (n < 0) continue;
      const std::int64_t got_ns = now_ns();
      if (parse_sensor_reply(std::string_view(reply_buffer.data(), static_cast<std::size_t>(n)), reply) !=
          ParseError::kNone) {
        ++stats.bad_replies;
      } else if (reply.ipoc == frame.ipoc) {
        answered = true;
        ++stats.replies;
        latencies_us.push_back(static_cast<double>(got_ns - sent_ns) * 1e-3);
        const Correction& c = reply.correction;
        stats.max_abs_correction_mm =
            std::max({stats.max_abs_correction_mm, std::abs(c.x_mm), std::abs(c.y_mm), std::abs(c.z_mm)});
        arm_.correct(c);
      } else if (reply.ipoc >= config_.ipoc_start && reply.ipoc < frame.ipoc &&
                 (reply.ipoc - config_.ipoc_start) % ipoc_step == 0) {
        ++stats.stale_replies;
      } else {
        ++stats.wrong_ipoc;
      }
    }
    if (answered) {
      missed_in_row = 0;
    } else {
      ++stats.late;
      if (++missed_in_row >= config_.timeout_cycles) {
        stats.stopped_by_timeout = true;
        break;
      }
    }
  }
  pthread_setschedparam(pthread_self(), old_policy, &old_param);  // the caller's thread again as it was
  stats.latency_max_us = latencies_us.empty() ? 0 : *std::max_element(latencies_us.begin(), latencies_us.end());
  stats.latency_p50_us = percentile(latencies_us, 0.50);
  stats.latency_p99_us = percentile(latencies_us, 0.99);
  return stats;
}

}  // namespace vpf::gateway
