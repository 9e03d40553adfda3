// Foxglove's view of an observation (CDR of Foxglove's schemas, frames) and the WebSocket
// protocol's messages, without sockets: what the recorder and vpf bridge send.
#include <gtest/gtest.h>

#include <fastcdr/Cdr.h>
#include <fastcdr/FastBuffer.h>
#include <Eigen/Geometry>

#include <numeric>
#include <stdexcept>

#include "foxglove/foxglove_schemas.h"
#include "foxglove/observation_views.h"
#include "foxglove/ws_protocol.h"
#include "pipeline/json.h"

namespace vpf::foxglove {
namespace {

template <class Message>
Message deserialize(std::vector<uint8_t> bytes) {
  eprosima::fastcdr::FastBuffer buffer(reinterpret_cast<char*>(bytes.data()), bytes.size());
  eprosima::fastcdr::Cdr cdr(buffer, eprosima::fastcdr::Cdr::DEFAULT_ENDIAN, eprosima::fastcdr::Cdr::DDS_CDR);
  cdr.read_encapsulation();
  Message message;
  message.deserialize(cdr);
  return message;
}

msg::Observation observation(uint32_t env_id, double yaw_rad) {
  msg::Observation o;
  o.key().env_id(env_id);
  o.tcp().x_m(0.25);
  o.tcp().y_m(-0.125);
  o.tcp().z_m(0.2);
  o.tcp().yaw_rad(yaw_rad);
  for (size_t i = 0; i < o.pixels().size(); ++i) o.pixels()[i] = static_cast<uint8_t>(i * 7);
  return o;
}

Eigen::Quaterniond eigen(const ::foxglove::Quaternion& q) { return {q.w(), q.x(), q.y(), q.z()}; }

TEST(FoxgloveViews, TheCameraImageIsTheObservationsPixelsAsRgb8RowsOfTheirFrame) {
  const msg::Observation o = observation(3, 0.0);
  const auto image = deserialize<::foxglove::RawImage>(camera_image_cdr(o, 5'000'000'123));
  EXPECT_EQ(image.width(), 64u);
  EXPECT_EQ(image.height(), 64u);
  EXPECT_EQ(image.step(), 192u);
  EXPECT_EQ(image.encoding(), "rgb8");
  EXPECT_EQ(image.frame_id(), "env3/camera");
  EXPECT_EQ(image.timestamp().sec(), 5u);
  EXPECT_EQ(image.timestamp().nsec(), 123u);
  ASSERT_EQ(image.data().size(), o.pixels().size());
  EXPECT_TRUE(std::equal(image.data().begin(), image.data().end(), o.pixels().begin()));
  EXPECT_EQ(camera_topic(3), "foxglove/env3/camera");
  EXPECT_TRUE(is_foxglove_topic(transform_topic(3)));
  EXPECT_FALSE(is_foxglove_topic("vpf/observation"));
}

TEST(FoxgloveViews, TheTcpTransformPlacesTheToolAndTheCameraLooksDownWithImageUpAlongTheHeading) {
  const double yaw_rad = 0.7;
  const auto tcp = deserialize<::foxglove::FrameTransform>(tcp_transform_cdr(observation(0, yaw_rad), 1));
  EXPECT_EQ(tcp.parent_frame_id(), "workbench");
  EXPECT_EQ(tcp.child_frame_id(), "env0/tcp");
  EXPECT_DOUBLE_EQ(tcp.translation().x(), 0.25);
  EXPECT_DOUBLE_EQ(tcp.translation().y(), -0.125);
  EXPECT_DOUBLE_EQ(tcp.translation().z(), 0.2);
  const auto mount = deserialize<::foxglove::FrameTransform>(camera_mount_cdr(0, 1));
  EXPECT_EQ(mount.parent_frame_id(), "env0/tcp");
  EXPECT_EQ(mount.child_frame_id(), "env0/camera");
  // Camera optical frame: +x image right, +y image down, +z into the image.
  const Eigen::Quaterniond camera_in_bench = eigen(tcp.rotation()) * eigen(mount.rotation());
  const Eigen::Vector3d image_up = camera_in_bench * Eigen::Vector3d(0, -1, 0);
  const Eigen::Vector3d image_right = camera_in_bench * Eigen::Vector3d(1, 0, 0);
  const Eigen::Vector3d view = camera_in_bench * Eigen::Vector3d(0, 0, 1);
  // The sim's convention (sim_publisher/camera/camera_config.h): image up = (cos yaw, sin yaw),
  // image right = (sin yaw, -cos yaw), looking down.
  EXPECT_TRUE(image_up.isApprox(Eigen::Vector3d(std::cos(yaw_rad), std::sin(yaw_rad), 0), 1e-12)) << image_up;
  EXPECT_TRUE(image_right.isApprox(Eigen::Vector3d(std::sin(yaw_rad), -std::cos(yaw_rad), 0), 1e-12)) << image_right;
  EXPECT_TRUE(view.isApprox(Eigen::Vector3d(0, 0, -1), 1e-12)) << view;
}

TEST(FoxgloveProtocol, MessageDataHeaderIsOpcodeSubscriptionAndTimeLittleEndian) {
  const auto header = message_data_header(0x04030201u, 0x0c0b0a0908070605ull);
  const std::array<uint8_t, 13> expected{1, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12};
  EXPECT_EQ(header, expected);
}

TEST(FoxgloveProtocol, ServerMessagesCarryTheSpecsFields) {
  const Json info = Json::parse(server_info_json("vpf bridge", "42"));
  EXPECT_EQ(info["op"], "serverInfo");
  EXPECT_EQ(info["name"], "vpf bridge");
  EXPECT_TRUE(info["capabilities"].is_array());
  EXPECT_EQ(info["sessionId"], "42");
  const Json advertise = Json::parse(
      advertise_json({{7, "foxglove/env0/camera", "cdr", kRawImageSchema, "module foxglove {};", "omgidl"}}));
  EXPECT_EQ(advertise["op"], "advertise");
  ASSERT_EQ(advertise["channels"].size(), 1u);
  EXPECT_EQ(advertise["channels"][0]["id"], 7);
  EXPECT_EQ(advertise["channels"][0]["schemaName"], "foxglove::RawImage");
  EXPECT_EQ(advertise["channels"][0]["schemaEncoding"], "omgidl");
  const Json status = Json::parse(status_json(StatusLevel::error, "no"));
  EXPECT_EQ(status["level"], 2);
}

TEST(FoxgloveProtocol, ClientRequestsParseAndBadOnesAreRefusedWithAReason) {
  const auto subscribe = std::get<SubscribeRequest>(
      parse_client_request(R"({"op":"subscribe","subscriptions":[{"id":0,"channelId":3},{"id":1,"channelId":5}]})"));
  ASSERT_EQ(subscribe.subscriptions.size(), 2u);
  EXPECT_EQ(subscribe.subscriptions[1].id, 1u);
  EXPECT_EQ(subscribe.subscriptions[1].channel_id, 5u);
  const auto unsubscribe =
      std::get<UnsubscribeRequest>(parse_client_request(R"({"op":"unsubscribe","subscriptionIds":[0,1]})"));
  EXPECT_EQ(unsubscribe.subscription_ids, (std::vector<uint32_t>{0, 1}));
  EXPECT_EQ(std::get<OtherRequest>(parse_client_request(R"({"op":"getParameters"})")).op, "getParameters");
  for (const char* bad : {"not json", "[1]", R"({"op":3})", R"({"op":"subscribe"})",
                          R"({"op":"subscribe","subscriptions":[{"id":-1,"channelId":3}]})",
                          R"({"op":"subscribe","subscriptions":[{"id":1,"channelId":4294967296}]})",
                          R"({"op":"unsubscribe","subscriptionIds":["a"]})"})
    EXPECT_THROW(parse_client_request(bad), std::invalid_argument) << bad;
}

TEST(FoxgloveProtocol, TheSubprotocolIsFoundInAnOfferList) {
  EXPECT_TRUE(offers_subprotocol("foxglove.websocket.v1", kSubprotocol));
  EXPECT_TRUE(offers_subprotocol("x, foxglove.websocket.v1 ,y", kSubprotocol));
  EXPECT_FALSE(offers_subprotocol("foxglove.websocket.v2", kSubprotocol));
  EXPECT_FALSE(offers_subprotocol("", kSubprotocol));
}

}  // namespace
}  // namespace vpf::foxglove
