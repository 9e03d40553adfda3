#include "robot_gateway/gateway/camera_source.h"

#include <chrono>
#include <cstring>
#include <filesystem>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "pipeline/errors.h"

namespace vpf::gateway {
namespace {

std::int64_t steady_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

bool is_device_index(const std::string& s) {
  return !s.empty() && s.size() <= 3 && s.find_first_not_of("0123456789") == std::string::npos;
}

}  // namespace

void to_observation_pixels(const cv::Mat& image, std::uint8_t* rgb_out) {
  cv::Mat bgr;
  if (image.channels() == 1)
    cv::cvtColor(image, bgr, cv::COLOR_GRAY2BGR);
  else if (image.channels() == 4)
    cv::cvtColor(image, bgr, cv::COLOR_BGRA2BGR);
  else
    bgr = image;
  cv::Mat small, rgb;
  cv::resize(bgr, small, cv::Size(kImageSidePx, kImageSidePx), 0, 0, cv::INTER_AREA);
  cv::cvtColor(small, rgb, cv::COLOR_BGR2RGB);
  if (rgb.depth() != CV_8U) rgb.convertTo(rgb, CV_8U);
  for (int row = 0; row < kImageSidePx; ++row)
    std::memcpy(rgb_out + row * kImageSidePx * 3, rgb.ptr<std::uint8_t>(row), kImageSidePx * 3);
}

CameraSource::CameraSource(const CameraConfig& config, const RsiServer& rsi) : config_(config), rsi_(rsi) {
  const std::string& source = config_.source;
  if (is_device_index(source)) {
    if (!capture_.open(std::stoi(source), cv::CAP_V4L2))
      throw InputError("camera.source: cannot open camera device " + source);
    description_ = "camera device " + source;
  } else if (source.rfind("/dev/", 0) == 0) {
    if (!capture_.open(source, cv::CAP_V4L2)) throw InputError("camera.source: cannot open camera device " + source);
    description_ = "camera device " + source;
  } else {
    if (!std::filesystem::exists(source)) throw InputError("camera.source: " + source + ": no such file");
    still_ = cv::imread(source, cv::IMREAD_COLOR);
    if (still_.empty()) {
      // Not an image: try it as a video.
      if (!capture_.open(source))
        throw InputError("camera.source: " + source + ": neither an image nor a video OpenCV can read");
      description_ = "video file " + source + " (looped)";
    } else {
      description_ = "still image " + source;
    }
  }
  cv::Mat first;
  if (!grab(first)) throw InputError("camera.source: " + source + ": no frame could be read");
}

CameraSource::~CameraSource() { stop(); }

void CameraSource::start() {
  stop_requested_ = false;
  thread_ = std::thread([this] { run(); });
}

void CameraSource::stop() {
  stop_requested_ = true;
  if (thread_.joinable()) thread_.join();
}

bool CameraSource::grab(cv::Mat& bgr) {
  if (!still_.empty()) {
    bgr = still_;
    return true;
  }
  if (capture_.read(bgr) && !bgr.empty()) return true;
  // A video file at its end starts over; a device that fails is counted and retried.
  capture_.set(cv::CAP_PROP_POS_FRAMES, 0);
  return capture_.read(bgr) && !bgr.empty();
}

void CameraSource::run() {
  const auto period = std::chrono::nanoseconds(static_cast<std::int64_t>(1e9 / config_.fps));
  auto next = std::chrono::steady_clock::now();
  CameraFrame frame;
  cv::Mat bgr;
  while (!stop_requested_) {
    // The pose is read at grab time: a camera frame belongs to the robot pose it saw.
    frame.has_pose = rsi_.snapshot(frame.pose) != 0;
    frame.grab_ns = steady_ns();
    if (grab(bgr)) {
      to_observation_pixels(bgr, frame.rgb.data());
      frame.number = grabbed_.fetch_add(1) + 1;
      std::lock_guard<std::mutex> lock(mutex_);
      newest_ = frame;
    } else {
      failures_.fetch_add(1);
    }
    next += period;
    const auto now = std::chrono::steady_clock::now();
    if (next < now) next = now;  // a slow device: do not try to catch up in a burst
    std::this_thread::sleep_until(next);
  }
}

bool CameraSource::latest(CameraFrame& out) const {
  std::lock_guard<std::mutex> lock(mutex_);
  if (newest_.number == 0) return false;
  out = newest_;
  return true;
}

}  // namespace vpf::gateway
