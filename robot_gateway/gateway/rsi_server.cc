#include "robot_gateway/gateway/rsi_server.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <pthread.h>
#include <sched.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <ctime>

#include "pipeline/errors.h"

namespace vpf::gateway {
namespace {

std::int64_t steady_ns() {
  timespec t{};
  clock_gettime(CLOCK_MONOTONIC, &t);
  return static_cast<std::int64_t>(t.tv_sec) * 1'000'000'000 + t.tv_nsec;
}

constexpr int kPollTimeoutMs = 50;  // how quickly stop() is noticed when no controller talks

void raise_max(std::atomic<std::uint64_t>& max, std::uint64_t value) {
  std::uint64_t seen = max.load(std::memory_order_relaxed);
  while (value > seen && !max.compare_exchange_weak(seen, value, std::memory_order_relaxed)) {
  }
}

}  // namespace

std::uint64_t RsiCounters::dropped_total() const {
  std::uint64_t total = 0;
  for (const auto& d : dropped) total += d.load();
  return total;
}

RsiServer::RsiServer(const GatewayConfig& config) : config_(config), limiter_(config.limits) {
  frame_.ipoc_text.reserve(32);
  socket_ = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  if (socket_ < 0) throw InputError(std::string("RSI: cannot create a UDP socket: ") + std::strerror(errno));
  sockaddr_in local{};
  local.sin_family = AF_INET;
  local.sin_port = htons(config_.rsi.port);
  const std::string where = config_.rsi.listen_address + ":" + std::to_string(config_.rsi.port);
  if (inet_pton(AF_INET, config_.rsi.listen_address.c_str(), &local.sin_addr) != 1) {
    ::close(socket_);
    throw InputError("RSI: listen_address '" + config_.rsi.listen_address + "' is not a numeric IPv4 address");
  }
  if (::bind(socket_, reinterpret_cast<sockaddr*>(&local), sizeof local) != 0) {
    const int error = errno;
    ::close(socket_);
    throw InputError("RSI: cannot listen on UDP " + where + ": " + std::strerror(error));
  }
  socklen_t length = sizeof local;
  getsockname(socket_, reinterpret_cast<sockaddr*>(&local), &length);
  port_ = ntohs(local.sin_port);
}

RsiServer::~RsiServer() {
  stop();
  if (socket_ >= 0) ::close(socket_);
}

void RsiServer::start() {
  stop_requested_ = false;
  thread_ = std::thread([this] { cycle_loop(); });
  apply_scheduling();
}

void RsiServer::stop() {
  stop_requested_ = true;
  if (thread_.joinable()) thread_.join();
}

// A real-time priority keeps DDS, the camera and the rest of the PC from delaying a reply;
// it needs CAP_SYS_NICE (or an rtprio limit). Without it the gateway still runs, and says so.
void RsiServer::apply_scheduling() {
  if (config_.rsi.realtime_priority > 0) {
    sched_param param{};
    param.sched_priority = config_.rsi.realtime_priority;
    if (const int e = pthread_setschedparam(thread_.native_handle(), SCHED_FIFO, &param); e != 0)
      scheduling_warning_ = "cannot run the RSI cycle thread with SCHED_FIFO priority " +
                            std::to_string(config_.rsi.realtime_priority) + ": " + std::strerror(e);
  }
  if (config_.rsi.cpu >= 0) {
    cpu_set_t set;
    CPU_ZERO(&set);
    CPU_SET(config_.rsi.cpu, &set);
    if (const int e = pthread_setaffinity_np(thread_.native_handle(), sizeof set, &set); e != 0)
      scheduling_warning_ += (scheduling_warning_.empty() ? "" : "; ") +
                             std::string("cannot pin the RSI thread to CPU ") + std::to_string(config_.rsi.cpu) + ": " +
                             std::strerror(e);
  }
}

void RsiServer::cycle_loop() {
  pollfd fd{socket_, POLLIN, 0};
  const std::int64_t cycle_ns = static_cast<std::int64_t>(config_.limits.cycle_s * 1e9);
  const std::int64_t spin_ns = static_cast<std::int64_t>(config_.rsi.busy_poll_us) * 1000;
  std::int64_t last_ns = 0;
  while (!stop_requested_.load(std::memory_order_relaxed)) {
    // Sleep until shortly before the next datagram is due, then spin until it arrives
    // (or the spin window has passed, then sleep again).
    const std::int64_t due_ns = last_ns + cycle_ns;
    const std::int64_t now_ns = steady_ns();
    int flags = MSG_TRUNC;
    if (spin_ns > 0 && last_ns > 0 && now_ns >= due_ns - spin_ns && now_ns <= due_ns + spin_ns) {
      flags |= MSG_DONTWAIT;
    } else {
      int timeout_ms = kPollTimeoutMs;
      if (spin_ns > 0 && last_ns > 0 && now_ns < due_ns - spin_ns)
        timeout_ms = static_cast<int>(std::max<std::int64_t>(0, (due_ns - spin_ns - now_ns) / 1'000'000));
      if (::poll(&fd, 1, timeout_ms) <= 0) continue;
    }
    sockaddr_storage peer{};
    socklen_t peer_length = sizeof peer;
    const ssize_t n = ::recvfrom(socket_, receive_buffer_.data(), receive_buffer_.size(), flags,
                                 reinterpret_cast<sockaddr*>(&peer), &peer_length);
    if (n >= 0) last_ns = steady_ns();
    const std::int64_t receive_ns = steady_ns();
    if (n < 0) continue;
    counters_.datagrams.fetch_add(1, std::memory_order_relaxed);
    std::memcpy(peer_storage_.data(), &peer, std::min<std::size_t>(peer_length, peer_storage_.size()));
    peer_length_ = peer_length;
    handle_datagram(receive_buffer_.data(), static_cast<std::size_t>(n), receive_ns);
  }
}

void RsiServer::handle_datagram(const char* data, std::size_t size, std::int64_t receive_ns) {
  // MSG_TRUNC reports the real size even when it exceeded the buffer.
  if (size > kMaxDatagramBytes) {
    counters_.dropped[static_cast<int>(DropReason::kOversized)].fetch_add(1, std::memory_order_relaxed);
    return;
  }
  const ParseError error = parse_robot_frame(std::string_view(data, size), frame_);
  if (error != ParseError::kNone) {
    counters_.dropped[static_cast<int>(DropReason::kMalformed)].fetch_add(1, std::memory_order_relaxed);
    counters_.parse_errors[static_cast<int>(error) & 15].fetch_add(1, std::memory_order_relaxed);
    return;
  }
  if (have_ipoc_ && frame_.ipoc == last_.ipoc) {  // the same cycle twice: answer it once
    counters_.dropped[static_cast<int>(DropReason::kDuplicateIpoc)].fetch_add(1, std::memory_order_relaxed);
    return;
  }
  if (have_ipoc_ && frame_.ipoc < last_.ipoc) counters_.ipoc_restarts.fetch_add(1, std::memory_order_relaxed);

  const double now_s = receive_ns * 1e-9;
  MotionCommand command;
  if (commands_.read(command) != 0 && command.id != last_command_id_) {
    last_command_id_ = command.id;
    limiter_.set_target(command.dx_m, command.dy_m, now_s, command.da_deg);
  }
  if (shutdown_requested_.load(std::memory_order_relaxed) && !shutdown_applied_) {
    limiter_.begin_shutdown();
    shutdown_applied_ = true;
  }
  const Correction correction = limiter_.step(frame_, now_s);
  counters_.watchdog_stops.store(limiter_.watchdog_stops(), std::memory_order_relaxed);
  const std::size_t length = format_sensor_reply(correction, frame_.ipoc_text, config_.rsi.sen_type,
                                                 reply_buffer_.data(), reply_buffer_.size());
  if (length == 0 ||
      ::sendto(socket_, reply_buffer_.data(), length, 0, reinterpret_cast<sockaddr*>(peer_storage_.data()),
               peer_length_) != static_cast<ssize_t>(length)) {
    counters_.send_failures.fetch_add(1, std::memory_order_relaxed);
  } else {
    counters_.answered.fetch_add(1, std::memory_order_relaxed);
  }
  raise_max(counters_.max_handle_ns, static_cast<std::uint64_t>(steady_ns() - receive_ns));

  // Everything below is for the other threads; the reply is already on its way.
  CycleSnapshot& s = last_;
  const bool first = !have_ipoc_;
  have_ipoc_ = true;
  const double dt_s = first ? 0.0 : (receive_ns - s.receive_ns) * 1e-9;
  s.cycle += 1;
  s.receive_ns = receive_ns;
  s.ipoc = frame_.ipoc;
  s.actual = frame_.actual;
  if (frame_.axis_actual_deg) {
    for (int i = 0; i < 6; ++i) {
      const double q = (*frame_.axis_actual_deg)[i];
      s.axis_velocity_deg_s[i] = (s.has_axes && dt_s > 0) ? (q - s.axis_deg[i]) / dt_s : 0.0;
      s.axis_deg[i] = q;
    }
    s.has_axes = true;
  }
  update_axes(frame_, s);
  if (s.has_power) {
    double power_w = 0;
    for (double p : s.axis_power_w) power_w += p;
    s.energy_j += power_w * dt_s;
  }
  s.correction = correction;
  s.move = limiter_.progress(frame_.actual);
  s.turn_rate_deg_s = limiter_.turn_rate_deg_s();
  s.applied_command_id = last_command_id_;
  s.shutting_down = shutdown_applied_;
  snapshots_.publish(s);
}

// Motor power from RSI's motor currents: axis torque k_i * I_i times axis speed.
void RsiServer::update_axes(const RobotFrame& frame, CycleSnapshot& s) const {
  s.has_power = false;
  if (!config_.power.axis_torque_nm_per_a || !frame.motor_current || !s.has_axes) return;
  const auto& k = *config_.power.axis_torque_nm_per_a;
  for (int i = 0; i < 6; ++i) {
    const double omega_rad_s = s.axis_velocity_deg_s[i] * M_PI / 180.0;
    s.axis_power_w[i] = std::fabs(k[i] * (*frame.motor_current)[i] * omega_rad_s);
  }
  s.has_power = true;
}

}  // namespace vpf::gateway
