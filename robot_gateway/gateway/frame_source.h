#pragma once
// Where the gateway's pictures come from: a camera on the robot PC (CameraSource) or the
// vpf/camera_frame topic (DdsCameraSource: a capture program elsewhere, or the camera twin
// `vpf sim --mode camera`). The node only asks for the newest frame and where it was taken.

#include <array>
#include <cstdint>
#include <string>

#include "idl/vpf_topics.h"
#include "robot_gateway/gateway/rsi_server.h"

namespace vpf::gateway {

inline constexpr int kImageSidePx = 64;
inline constexpr std::size_t kImageBytes = kImageSidePx * kImageSidePx * 3;

struct CameraFrame {
  std::array<std::uint8_t, kImageBytes> rgb{};  // row-major, row 0 at the top
  std::int64_t grab_ns = 0;                     // steady (monotonic) clock of this PC
  std::uint64_t number = 0;                     // 1, 2, ... (0: no frame yet)
  // Where the camera was: a local camera keeps the newest RSI cycle at grab time, a frame
  // from DDS brings its TCP pose in the workbench frame.
  CycleSnapshot pose;
  bool has_pose = false;
  bool pose_is_workbench = false;
  msg::TcpPose workbench_tcp;
};

class FrameSource {
 public:
  virtual ~FrameSource() = default;
  virtual void start() = 0;
  virtual void stop() = 0;
  // Copies the newest frame; false before the first one.
  virtual bool latest(CameraFrame& out) const = 0;
  virtual std::uint64_t frames_grabbed() const = 0;
  virtual const std::string& description() const = 0;
};

}  // namespace vpf::gateway
