#include "recorder/control.h"

#include <poll.h>
#include <termios.h>
#include <unistd.h>

#include <cstdio>

#include "pipeline/clock.h"

namespace vpf::recorder {

// Non-canonical, no-echo stdin while running, so single key presses arrive at once.
struct ControlChannel::Terminal {
  termios saved{};
  bool active = false;
  Terminal() {
    if (!isatty(STDIN_FILENO) || tcgetattr(STDIN_FILENO, &saved) != 0) return;
    termios raw = saved;
    raw.c_lflag &= static_cast<tcflag_t>(~(ICANON | ECHO));
    raw.c_cc[VMIN] = 0;
    raw.c_cc[VTIME] = 0;
    active = tcsetattr(STDIN_FILENO, TCSANOW, &raw) == 0;
  }
  ~Terminal() {
    if (active) tcsetattr(STDIN_FILENO, TCSANOW, &saved);
  }
  char key() const {
    if (!active) return 0;
    pollfd fd{STDIN_FILENO, POLLIN, 0};
    char c = 0;
    if (::poll(&fd, 1, 0) > 0 && read(STDIN_FILENO, &c, 1) == 1) return c;
    return 0;
  }
};

namespace {
DdsOptions control_dds(DdsOptions dds, const std::string& source) {
  dds.participant_name = "vpf " + source + " control";
  return dds;
}
}  // namespace

ControlChannel::ControlChannel(const DdsOptions& dds, std::string source, std::string file)
    : source_(std::move(source)),
      file_(std::move(file)),
      participant_(control_dds(dds, source_)),
      commands_(participant_),
      status_(participant_),
      terminal_(std::make_unique<Terminal>()) {
  if (terminal_->active) std::fprintf(stderr, "vpf %s: space pauses / resumes, q stops\n", source_.c_str());
}

ControlChannel::~ControlChannel() = default;

void ControlChannel::poll() {
  commands_.take_each(
      [&](const Sample<msg::RecorderControl>& s) {
        if (!s.data.target().empty() && s.data.target() != source_) return;
        if (s.data.kind() == msg::CONTROL_PAUSE) paused_ = true;
        if (s.data.kind() == msg::CONTROL_RESUME) paused_ = false;
        if (s.data.kind() == msg::CONTROL_STOP) stop_ = true;
      },
      std::chrono::nanoseconds(0));
  const char key = terminal_->key();
  if (key == ' ') paused_ = !paused_;
  if (key == 'q' || key == 'Q') stop_ = true;
}

bool ControlChannel::paused() {
  poll();
  return paused_;
}

bool ControlChannel::stop_requested() {
  poll();
  return stop_;
}

void ControlChannel::publish_status(const std::string& state, uint64_t messages, uint64_t bytes, double position_s,
                                    double duration_s, bool final) {
  const int64_t now_ns = steady_clock_ns();
  if (!final && now_ns - last_status_ns_ < 500'000'000) return;
  last_status_ns_ = now_ns;
  msg::RecorderStatus status;
  status.source(source_);
  status.file(file_);
  status.state(state);
  status.messages(messages);
  status.bytes(bytes);
  status.position_s(position_s);
  status.duration_s(duration_s);
  status_.write(status);
  if (final) status_.wait_acknowledged(std::chrono::seconds(2));
}

}  // namespace vpf::recorder
