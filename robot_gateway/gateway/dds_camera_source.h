#pragma once
// camera.source: dds — the gateway's pictures come from the vpf/camera_frame topic: a
// capture program on the robot PC, or the camera twin (`vpf sim --mode camera`) that renders
// the workbench at the pose this gateway reports on vpf/robot_state. A thread takes every
// frame for this env id and keeps the newest, with the TCP pose and stamp it came with.
// The stamp must be on this PC's monotonic clock (see the IDL), so the node can tell a
// frame taken after a step settled from one taken before.

#include <atomic>
#include <cstdint>
#include <mutex>
#include <string>
#include <thread>

#include "pipeline/participant.h"
#include "pipeline/reader.h"
#include "robot_gateway/gateway/frame_source.h"

namespace vpf::gateway {

class DdsCameraSource : public FrameSource {
 public:
  DdsCameraSource(Participant& participant, std::uint32_t env_id);
  ~DdsCameraSource() override;
  DdsCameraSource(const DdsCameraSource&) = delete;
  DdsCameraSource& operator=(const DdsCameraSource&) = delete;

  void start() override;
  void stop() override;
  bool latest(CameraFrame& out) const override;
  std::uint64_t frames_grabbed() const override { return received_.load(); }
  // Frames for other env ids (another robot's camera on the same domain) are not counted.
  const std::string& description() const override { return description_; }

 private:
  void run();

  std::uint32_t env_id_;
  Reader<msg::CameraFrame> frames_;
  std::string description_;
  std::thread thread_;
  std::atomic<bool> stop_requested_{false};
  std::atomic<std::uint64_t> received_{0};
  mutable std::mutex mutex_;
  CameraFrame newest_;
};

}  // namespace vpf::gateway
