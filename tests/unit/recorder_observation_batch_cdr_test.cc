// The recorder cuts observations out of a vpf/observation_batch sample's bytes
// (recorder/observation_batch_cdr.h): each must be byte for byte what Fast DDS serializes
// for that observation alone, and malformed batches must be refused with a reason.
#include <gtest/gtest.h>

#include <fastdds/rtps/common/SerializedPayload.h>

#include "pipeline/topics.h"
#include "recorder/observation_batch_cdr.h"

namespace vpf::recorder {
namespace {

template <class T>
std::vector<uint8_t> serialized(const T& message) {
  typename TopicTraits<T>::PubSubType type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.m_typeSize);
  EXPECT_TRUE(type.serialize(const_cast<T*>(&message), &payload));
  return std::vector<uint8_t>(payload.data, payload.data + payload.length);
}

msg::Observation observation(uint32_t step) {
  msg::Observation o;
  o.key().env_id(3);
  o.key().episode(7);
  o.key().step(step);
  o.stamp_ns(1000 + step);
  o.tcp().x_m(0.1 * step);
  o.tcp().yaw_rad(-0.5);
  for (size_t b = 0; b < o.pixels().size(); b += 97) o.pixels()[b] = static_cast<uint8_t>(step + b);
  return o;
}

TEST(ObservationBatchCdr, EachObservationIsTheBytesOfItsOwnSample) {
  msg::ObservationBatch batch;
  batch.first_sequence(41);
  batch.count(3);
  for (uint32_t i = 0; i < 3; ++i) batch.observations()[i] = observation(i);
  const std::vector<uint8_t> cdr = serialized(batch);
  std::string error;
  const auto view = view_observation_batch(cdr, error);
  ASSERT_TRUE(view) << error;
  EXPECT_EQ(view->first_sequence, 41u);
  EXPECT_EQ(view->count, 3u);
  for (uint32_t i = 0; i < 3; ++i)
    EXPECT_EQ(view->observation_cdr(i), serialized(observation(i))) << "observation " << i;
}

TEST(ObservationBatchCdr, MalformedBatchesAreRefusedWithAReason) {
  msg::ObservationBatch batch;
  batch.count(2);
  std::vector<uint8_t> cdr = serialized(batch);
  std::string error;

  std::vector<uint8_t> short_cdr(cdr.begin(), cdr.begin() + 10);
  EXPECT_FALSE(view_observation_batch(short_cdr, error));
  EXPECT_NE(error.find("shorter than its header"), std::string::npos) << error;

  std::vector<uint8_t> big_endian = cdr;
  big_endian[1] = 0x00;
  EXPECT_FALSE(view_observation_batch(big_endian, error));
  EXPECT_NE(error.find("little-endian"), std::string::npos) << error;

  std::vector<uint8_t> too_many = cdr;
  too_many[4 + 8] = 9;  // count
  EXPECT_FALSE(view_observation_batch(too_many, error));
  EXPECT_NE(error.find("claims 9 observations"), std::string::npos) << error;

  std::vector<uint8_t> truncated(cdr.begin(), cdr.begin() + 4 + 16 + 12344 + 100);  // 2 claimed, 1 there
  EXPECT_FALSE(view_observation_batch(truncated, error));
  EXPECT_NE(error.find("claims 2 observations"), std::string::npos) << error;
}

}  // namespace
}  // namespace vpf::recorder
