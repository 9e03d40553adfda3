// What vpf's readers (pipeline/reader.h) promise in one process, on real DDS: observations
// sent 8 to a sample (pipeline/batch_writer.h) reach both kinds of reader one by one with
// the writer's numbering, including a last, partial batch. (A reader that stops taking is
// tested across processes, ObservationDelivery.APausedPullReaderLosesNothing: inside one
// process Fast DDS 2.9's intra-process delivery did not resend a sample the full reader
// history had refused, and the writer stood still.) DDS domains 219, 220.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <mutex>
#include <thread>
#include <vector>

#include "pipeline/batch_writer.h"
#include "pipeline/participant.h"
#include "pipeline/reader.h"
#include "pipeline/writer.h"
#include "tests/integration/dds_test_support.h"

namespace vpf {
namespace {

using std::chrono::milliseconds;

msg::Observation observation(uint32_t step) {
  msg::Observation o;
  o.key().step(step);
  o.pixels()[0] = static_cast<uint8_t>(step);
  o.pixels()[12287] = static_cast<uint8_t>(step * 7);
  return o;
}

// Checks that the steps come as 0, 1, 2, ... with matching pixels and sequence numbers.
struct OrderCheck {
  uint32_t next_step = 0;
  uint64_t first_sequence = 0;
  uint32_t wrong = 0;
  void check(const Sample<msg::Observation>& s) {
    if (next_step == 0) first_sequence = s.id.sequence_number;
    const bool ok = s.data.key().step() == next_step && s.data.pixels()[0] == static_cast<uint8_t>(next_step) &&
                    s.data.pixels()[12287] == static_cast<uint8_t>(next_step * 7) &&
                    s.id.sequence_number == first_sequence + next_step;
    wrong += ok ? 0 : 1;
    ++next_step;
  }
};

TEST(ReaderDelivery, BatchedObservationsReachAPullReaderOneByOneWithTheWritersNumbers) {
  Participant participant(testing::test_dds(219));
  Reader<msg::Observation> reader(participant);
  ObservationBatchWriter writer(participant);
  ASSERT_TRUE(writer.wait_for_readers(1, milliseconds(5000)));
  constexpr uint32_t kCount = 8 * 50 + 3;  // a partial last batch
  std::thread write_all([&] {
    for (uint32_t i = 0; i < kCount; ++i) writer.write(observation(i));
    writer.flush();
  });
  OrderCheck order;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (order.next_step < kCount && std::chrono::steady_clock::now() < deadline)
    reader.take_each([&](const Sample<msg::Observation>& s) { order.check(s); }, milliseconds(100));
  write_all.join();
  EXPECT_EQ(order.next_step, kCount);
  EXPECT_EQ(order.wrong, 0u);
  EXPECT_EQ(order.first_sequence, 1u) << "the writer numbers observations from 1";
  EXPECT_EQ(writer.batches_written(), 51u);
  EXPECT_EQ(writer.observations_written(), kCount);
}

TEST(ReaderDelivery, ACallbackReaderGetsSingleAndBatchedObservationsInTheReceiveThread) {
  Participant participant(testing::test_dds(220));
  std::mutex mutex;
  OrderCheck single, batched;
  std::atomic<uint32_t> calls{0};
  CallbackReader<msg::Observation> reader(participant, [&](msg::Observation& data, const SampleIdentity& id) {
    Sample<msg::Observation> s{data, id};
    std::lock_guard lock(mutex);
    // The two writers have their own GUIDs: tell them apart by the step range.
    if (s.data.key().step() >= 100000) {
      s.data.key().step(s.data.key().step() - 100000);
      batched.check(s);
    } else {
      single.check(s);
    }
    ++calls;
  });
  Writer<msg::Observation> single_writer(participant);
  ObservationBatchWriter batch_writer(participant);
  ASSERT_TRUE(single_writer.wait_for_readers(1, milliseconds(5000)));
  ASSERT_TRUE(batch_writer.wait_for_readers(1, milliseconds(5000)));
  constexpr uint32_t kCount = 300;
  for (uint32_t i = 0; i < kCount; ++i) {
    ASSERT_TRUE(single_writer.write(observation(i)));
    msg::Observation o = observation(i);
    o.key().step(i + 100000);
    ASSERT_TRUE(batch_writer.write(o));
  }
  ASSERT_TRUE(batch_writer.wait_acknowledged(milliseconds(10000)));
  ASSERT_TRUE(single_writer.wait_acknowledged(milliseconds(10000)));
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while (calls.load() < 2 * kCount && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(milliseconds(10));
  std::lock_guard lock(mutex);
  EXPECT_EQ(single.next_step, kCount);
  EXPECT_EQ(batched.next_step, kCount);
  EXPECT_EQ(single.wrong + batched.wrong, 0u);
  EXPECT_EQ(reader.delivered(), 2u * kCount);
}

}  // namespace
}  // namespace vpf
