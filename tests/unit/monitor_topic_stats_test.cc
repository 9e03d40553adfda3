// TopicStats counts what a monitor received and finds the samples it missed from
// each writer's sequence numbers.
#include "monitor/topic_stats.h"

#include <gtest/gtest.h>

namespace vpf::monitor {
namespace {

SampleIdentity from_writer(uint8_t writer, uint64_t sequence, int64_t reception_ns) {
  SampleIdentity id;
  id.writer_guid[15] = writer;
  id.sequence_number = sequence;
  id.reception_stamp_ns = reception_ns;
  return id;
}

TEST(TopicStats, ContiguousSequenceHasNoLoss) {
  TopicStats stats;
  for (uint64_t s = 1; s <= 100; ++s) stats.on_sample(from_writer(1, s, s * 1'000'000), {});
  EXPECT_EQ(stats.count(), 100u);
  EXPECT_EQ(stats.lost(), 0u);
  EXPECT_EQ(stats.out_of_order(), 0u);
  EXPECT_NEAR(stats.mean_rate_hz(), 1000.0, 1e-6);  // one sample per millisecond
}

TEST(TopicStats, GapsAreCountedPerWriter) {
  TopicStats stats;
  stats.on_sample(from_writer(1, 1, 0), {});
  stats.on_sample(from_writer(2, 10, 1), {});  // another writer starts anywhere
  stats.on_sample(from_writer(1, 4, 2), {});   // 2 and 3 missed
  stats.on_sample(from_writer(2, 11, 3), {});
  stats.on_sample(from_writer(2, 15, 4), {});  // 12..14 missed
  EXPECT_EQ(stats.lost(), 5u);
  EXPECT_EQ(stats.writers(), 2u);
}

TEST(TopicStats, RepeatsAndReorderingAreFlagged) {
  TopicStats stats;
  stats.on_sample(from_writer(1, 1, 0), {});
  stats.on_sample(from_writer(1, 3, 1), {});
  stats.on_sample(from_writer(1, 2, 2), {});  // late
  stats.on_sample(from_writer(1, 3, 3), {});  // duplicate
  EXPECT_EQ(stats.out_of_order(), 2u);
  EXPECT_EQ(stats.lost(), 1u);  // counted when 3 came before 2; the late 2 does not undo it
}

TEST(TopicStats, KeepsLatestStepAndMeanReward) {
  TopicStats stats;
  stats.on_sample(from_writer(1, 1, 0), {0u, 4u, 7u, 10.0, 0.004});
  stats.on_sample(from_writer(1, 2, 1), {0u, 4u, 8u, -1.0, 0.03});
  EXPECT_EQ(*stats.last().step, 8u);
  EXPECT_EQ(*stats.last().episode, 4u);
  EXPECT_DOUBLE_EQ(*stats.last().distance_m, 0.03);
  EXPECT_DOUBLE_EQ(stats.mean_reward(), 4.5);
}

}  // namespace
}  // namespace vpf::monitor
