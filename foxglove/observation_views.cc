#include "foxglove/observation_views.h"

#include <cmath>

#include <fastcdr/Cdr.h>
#include <fastcdr/FastBuffer.h>

#include "foxglove/foxglove_schemas.h"

namespace vpf::foxglove {
namespace {

std::string env_frame(uint32_t env_id, const char* frame) { return "env" + std::to_string(env_id) + "/" + frame; }

::foxglove::Time foxglove_time(int64_t stamp_ns) {
  ::foxglove::Time time;
  const int64_t clamped_ns = stamp_ns < 0 ? 0 : stamp_ns;
  time.sec(static_cast<uint32_t>(clamped_ns / 1'000'000'000));
  time.nsec(static_cast<uint32_t>(clamped_ns % 1'000'000'000));
  return time;
}

// The CDR of a generated type, as a DDS writer would put it on the wire: encapsulation
// header (CDR, little endian), then the XCDR1 body.
template <class Message>
std::vector<uint8_t> serialize(const Message& message) {
  std::vector<uint8_t> bytes(4 + Message::getCdrSerializedSize(message));
  eprosima::fastcdr::FastBuffer buffer(reinterpret_cast<char*>(bytes.data()), bytes.size());
  eprosima::fastcdr::Cdr cdr(buffer, eprosima::fastcdr::Cdr::Endianness::LITTLE_ENDIANNESS,
                             eprosima::fastcdr::Cdr::DDS_CDR);
  cdr.serialize_encapsulation();
  message.serialize(cdr);
  bytes.resize(cdr.getSerializedDataLength());
  return bytes;
}

::foxglove::Quaternion quaternion(double x, double y, double z, double w) {
  ::foxglove::Quaternion q;
  q.x(x);
  q.y(y);
  q.z(z);
  q.w(w);
  return q;
}

::foxglove::FrameTransform transform(int64_t stamp_ns, std::string parent, std::string child) {
  ::foxglove::FrameTransform t;
  t.timestamp(foxglove_time(stamp_ns));
  t.parent_frame_id(std::move(parent));
  t.child_frame_id(std::move(child));
  return t;
}

}  // namespace

std::string camera_topic(uint32_t env_id) { return "foxglove/env" + std::to_string(env_id) + "/camera"; }
std::string transform_topic(uint32_t env_id) { return "foxglove/env" + std::to_string(env_id) + "/tf"; }
bool is_foxglove_topic(const std::string& topic) { return topic.rfind("foxglove/", 0) == 0; }

std::vector<uint8_t> camera_image_cdr(const msg::Observation& observation, int64_t stamp_ns) {
  ::foxglove::RawImage image;
  image.timestamp(foxglove_time(stamp_ns));
  image.frame_id(env_frame(observation.key().env_id(), "camera"));
  image.width(msg::IMAGE_WIDTH_PX);
  image.height(msg::IMAGE_HEIGHT_PX);
  image.encoding("rgb8");  // vpf's pixels: RGB, row 0 at the top, row-major (idl/vpf_topics.idl)
  image.step(msg::IMAGE_WIDTH_PX * msg::IMAGE_CHANNELS);
  const auto& pixels = observation.pixels();
  image.data(std::vector<uint8_t>(pixels.begin(), pixels.end()));
  return serialize(image);
}

std::vector<uint8_t> tcp_transform_cdr(const msg::Observation& observation, int64_t stamp_ns) {
  const msg::TcpPose& tcp = observation.tcp();
  ::foxglove::FrameTransform t = transform(stamp_ns, kWorkbenchFrame, env_frame(observation.key().env_id(), "tcp"));
  t.translation().x(tcp.x_m());
  t.translation().y(tcp.y_m());
  t.translation().z(tcp.z_m());
  t.rotation(quaternion(0, 0, std::sin(tcp.yaw_rad() / 2), std::cos(tcp.yaw_rad() / 2)));  // yaw about z
  return serialize(t);
}

std::vector<uint8_t> camera_mount_cdr(uint32_t env_id, int64_t stamp_ns) {
  // The optical frame in TCP axes: image right (+x) = -y_tcp, image down (+y) = -x_tcp,
  // into the image (+z) = -z_tcp: a half turn about (1, -1, 0) / sqrt(2).
  ::foxglove::FrameTransform t = transform(stamp_ns, env_frame(env_id, "tcp"), env_frame(env_id, "camera"));
  t.rotation(quaternion(M_SQRT1_2, -M_SQRT1_2, 0, 0));
  return serialize(t);
}

}  // namespace vpf::foxglove
