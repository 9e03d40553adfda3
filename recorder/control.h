#pragma once
// Pause / resume / stop for `vpf record` and `vpf replay`, from the terminal (space
// toggles pause, q stops, when stdin is a terminal) and from vpf/recorder_control;
// state and progress go out on vpf/recorder_status twice a second.

#include <memory>
#include <string>

#include "pipeline/participant.h"
#include "pipeline/reader.h"
#include "pipeline/writer.h"

namespace vpf::recorder {

class ControlChannel {
 public:
  // `source`: "record" or "replay" (commands target it by that name, or "" for both).
  // The channel has a participant of its own: the recorder's participant may hold raw
  // views of these very topics (when it records them).
  ControlChannel(const DdsOptions& dds, std::string source, std::string file);
  ~ControlChannel();  // restores the terminal

  bool paused();
  bool stop_requested();
  // Rate-limited to 2 Hz, except the `final` status, which also waits (up to 2 s) until
  // every reader has it: the process ends next, and a sample still being repaired (a reader
  // that fell behind under load) would otherwise die with its writer.
  void publish_status(const std::string& state, uint64_t messages, uint64_t bytes, double position_s, double duration_s,
                      bool final = false);

 private:
  void poll();

  std::string source_, file_;
  Participant participant_;
  Reader<msg::RecorderControl> commands_;
  Writer<msg::RecorderStatus> status_;
  bool paused_ = false, stop_ = false;
  int64_t last_status_ns_ = 0;
  struct Terminal;
  std::unique_ptr<Terminal> terminal_;
};

}  // namespace vpf::recorder
