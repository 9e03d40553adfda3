#pragma once
// The tool camera on the robot PC: a thread that grabs frames at the configured rate from
// a V4L2 device, a video file (looped) or a still image, shrinks each to the 64x64 RGB the
// policy sees, and keeps the newest one together with the RSI pose at the moment it was
// grabbed (so an observation says where the robot was when the picture was taken).
// Not real-time: it never touches the RSI cycle thread, only reads its snapshots.

#include <atomic>
#include <cstdint>
#include <mutex>
#include <string>
#include <thread>

#include <opencv2/core.hpp>
#include <opencv2/videoio.hpp>

#include "robot_gateway/gateway/frame_source.h"
#include "robot_gateway/gateway/gateway_config.h"
#include "robot_gateway/gateway/rsi_server.h"

namespace vpf::gateway {

// Shrinks any BGR/gray image to 64x64 RGB (INTER_AREA: averages, no aliasing).
void to_observation_pixels(const cv::Mat& image, std::uint8_t* rgb_out);

class CameraSource : public FrameSource {
 public:
  // Opens the source now, so a bad device or file is an InputError at start-up.
  CameraSource(const CameraConfig& config, const RsiServer& rsi);
  ~CameraSource();
  CameraSource(const CameraSource&) = delete;
  CameraSource& operator=(const CameraSource&) = delete;

  void start() override;
  void stop() override;
  bool latest(CameraFrame& out) const override;
  std::uint64_t frames_grabbed() const override { return grabbed_.load(); }
  std::uint64_t grab_failures() const { return failures_.load(); }
  const std::string& description() const override { return description_; }

 private:
  void run();
  bool grab(cv::Mat& bgr);

  CameraConfig config_;
  const RsiServer& rsi_;
  cv::VideoCapture capture_;
  cv::Mat still_;  // set when the source is an image file
  std::string description_;
  std::thread thread_;
  std::atomic<bool> stop_requested_{false};
  std::atomic<std::uint64_t> grabbed_{0}, failures_{0};
  mutable std::mutex mutex_;
  CameraFrame newest_;
};

}  // namespace vpf::gateway
