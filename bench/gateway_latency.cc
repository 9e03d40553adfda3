// RSI reply latency of the real gateway process, beside a bare UDP echo in the same run.
// The controller side is the in-project RSI emulator (absolute 4 ms deadlines, SCHED_FIFO
// where allowed); latency = datagram sent -> reply with the right IPOC received.
//   1. echo:             a thread that answers each <Rob> with a fixed <Sen> and its IPOC
//   2. gateway:          `vpf-gateway` (SCHED_FIFO cycle thread), DDS idle
//   3. gateway + DDS:    the same while `vpf_bench_observation_delivery --role pair` floods
//                        the gateway's DDS domain with camera-size observations
//   4. gateway busy_poll_us 1000: spins +-1 ms around each datagram's due time, DDS idle
// usage: vpf_bench_gateway_latency [--seconds 60] [--domain 210] [--port 49710]
#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <pthread.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

#include "pipeline/cli_args.h"
#include "pipeline/command_main.h"
#include "robot_gateway/rsi/rsi_emulator.h"
#include "tests/integration/child_process.h"

namespace {

using vpf::gateway::EmulatorConfig;
using vpf::gateway::EmulatorStats;

// The least a UDP peer can do: find the IPOC and send it back in a fixed reply.
class EchoServer {
 public:
  explicit EchoServer(int port) {
    socket_ = ::socket(AF_INET, SOCK_DGRAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_port = htons(static_cast<uint16_t>(port));
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    if (::bind(socket_, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0) throw std::runtime_error("echo: bind failed");
    thread_ = std::thread([this] { run(); });
    sched_param p{};
    p.sched_priority = 60;
    pthread_setschedparam(thread_.native_handle(), SCHED_FIFO, &p);
  }
  ~EchoServer() {
    stop_ = true;
    thread_.join();
    ::close(socket_);
  }

 private:
  void run() {
    char in[65536], out[256];
    pollfd fd{socket_, POLLIN, 0};
    while (!stop_) {
      if (::poll(&fd, 1, 50) <= 0) continue;
      sockaddr_storage peer{};
      socklen_t peer_len = sizeof peer;
      const ssize_t n = ::recvfrom(socket_, in, sizeof in - 1, 0, reinterpret_cast<sockaddr*>(&peer), &peer_len);
      if (n <= 0) continue;
      in[n] = 0;
      const char* begin = std::strstr(in, "<IPOC>");
      const char* end = begin ? std::strstr(begin, "</IPOC>") : nullptr;
      if (!end) continue;
      const int len = std::snprintf(out, sizeof out,
                                    "<Sen Type=\"ImFree\"><RKorr X=\"0.0000\" Y=\"0.0000\" Z=\"0.0000\" A=\"0.0000\" "
                                    "B=\"0.0000\" C=\"0.0000\"/><IPOC>%.*s</IPOC></Sen>",
                                    static_cast<int>(end - begin - 6), begin + 6);
      ::sendto(socket_, out, len, 0, reinterpret_cast<sockaddr*>(&peer), peer_len);
    }
  }
  int socket_ = -1;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

EmulatorStats measure(int port, double seconds) {
  EmulatorConfig c;
  c.port = static_cast<uint16_t>(port);
  c.realtime_priority = 70;
  c.timeout_cycles = 1'000'000;  // measure, never stop
  vpf::gateway::RsiEmulator emulator(c);
  return emulator.run(static_cast<uint64_t>(seconds / c.cycle_s));
}

void print_row(const char* name, const EmulatorStats& s, const EmulatorStats& echo) {
  std::printf("%-26s %8llu %6llu %9.0f %9.0f %9.0f   %5.2fx %5.2fx\n", name, static_cast<unsigned long long>(s.cycles),
              static_cast<unsigned long long>(s.late), s.latency_p50_us, s.latency_p99_us, s.latency_max_us,
              s.latency_p50_us / echo.latency_p50_us, s.latency_p99_us / echo.latency_p99_us);
  if (!s.scheduling_warning.empty()) std::printf("   (emulator: %s)\n", s.scheduling_warning.c_str());
}

std::string gateway_config(int port, bool busy_poll) {
  const std::string file =
      std::filesystem::temp_directory_path() / ("vpf_bench_gateway_" + std::to_string(getpid()) + ".yaml");
  std::ofstream(file) << "rsi:\n  listen_address: 127.0.0.1\n  port: " << port << "\n  realtime_priority: 60\n"
                      << "  busy_poll_us: " << (busy_poll ? 1000 : 0) << "\n";
  return file;
}

EmulatorStats measure_gateway(int port, double seconds, const std::string& domain, bool busy_poll = false) {
  vpf::testing::ChildProcess gateway("vpf-gateway",
                                     {"--config", gateway_config(port, busy_poll), "--domain", domain, "--quiet"});
  for (int i = 0; i < 400 && gateway.stderr_text().find("RSI on udp") == std::string::npos; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(25));  // socket bound, DDS up
  EmulatorStats s = measure(port, seconds);
  gateway.signal(SIGTERM);
  gateway.wait(std::chrono::seconds(10));
  if (gateway.stderr_text().find("warning") != std::string::npos)
    std::printf("   (gateway: %s)\n", gateway.stderr_text().c_str());
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  return vpf::run_command("vpf_bench_gateway_latency", [&] {
    vpf::CliArgs args("vpf_bench_gateway_latency",
                      "RSI reply latency: bare UDP echo vs vpf-gateway, with/without DDS load");
    args.add_option("seconds", "S", "length of each measurement", "60");
    args.add_option("domain", "N", "DDS domain of the gateway and the load", "210");
    args.add_option("port", "PORT", "first UDP port to use", "49710");
    if (!args.parse(argc, argv)) return 0;
    const double seconds = args.get_double("seconds");
    const int port = static_cast<int>(args.get_int("port"));
    const std::string domain = args.get("domain");
    std::printf("RSI 4 ms cycles, %.0f s each (goal: p99 < 200 us, max < 1 ms, zero late)\n", seconds);
    std::printf("%-26s %8s %6s %9s %9s %9s   %6s %6s\n", "peer", "cycles", "late", "p50 us", "p99 us", "max us",
                "p50/e", "p99/e");
    EmulatorStats echo;
    {
      EchoServer server(port);
      echo = measure(port, seconds);
    }
    print_row("bare UDP echo", echo, echo);
    print_row("vpf-gateway", measure_gateway(port + 1, seconds, domain), echo);
    vpf::testing::ChildProcess flood("vpf_bench_observation_delivery", {"--role", "pair", "--profile", "stream",
                                                                        "--count", "100000000", "--domain", domain});
    std::this_thread::sleep_for(std::chrono::seconds(1));
    print_row("vpf-gateway + DDS flood", measure_gateway(port + 2, seconds, domain), echo);
    flood.signal(SIGKILL);
    flood.wait(std::chrono::seconds(5));
    print_row("vpf-gateway busy_poll_us 1000", measure_gateway(port + 3, seconds, domain, true), echo);
    return 0;
  });
}
