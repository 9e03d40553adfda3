#include "robot_gateway/gateway/dds_camera_source.h"

#include <chrono>
#include <cstring>

namespace vpf::gateway {

DdsCameraSource::DdsCameraSource(Participant& participant, std::uint32_t env_id)
    : env_id_(env_id),
      frames_(participant),
      description_("vpf/camera_frame for env " + std::to_string(env_id) + " on DDS domain " +
                   std::to_string(participant.options().domain_id)) {}

DdsCameraSource::~DdsCameraSource() { stop(); }

void DdsCameraSource::start() {
  stop_requested_ = false;
  thread_ = std::thread([this] { run(); });
}

void DdsCameraSource::stop() {
  stop_requested_ = true;
  if (thread_.joinable()) thread_.join();
}

void DdsCameraSource::run() {
  CameraFrame frame;
  while (!stop_requested_) {
    // Take every sample (a reliable reader that stops taking blocks the camera's writer),
    // keep the newest of this env's.
    frames_.take_each(
        [&](const Sample<msg::CameraFrame>& s) {
          if (s.data.env_id() != env_id_) return;
          std::memcpy(frame.rgb.data(), s.data.pixels().data(), kImageBytes);
          frame.grab_ns = s.data.stamp_ns();
          frame.number = received_.fetch_add(1) + 1;
          frame.has_pose = true;
          frame.pose_is_workbench = true;
          frame.workbench_tcp = s.data.tcp();
          std::lock_guard<std::mutex> lock(mutex_);
          newest_ = frame;
        },
        std::chrono::milliseconds(20));
  }
}

bool DdsCameraSource::latest(CameraFrame& out) const {
  std::lock_guard<std::mutex> lock(mutex_);
  if (newest_.number == 0) return false;
  out = newest_;
  return true;
}

}  // namespace vpf::gateway
