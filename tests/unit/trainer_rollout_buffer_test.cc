// The rollout buffer when an env is lost mid-episode: the steps of its open episode leave,
// every other step keeps its data, order and episode links, and the buffer fills on.
#include <gtest/gtest.h>

#include <vector>

#include "trainer/data/expert_samples.h"
#include "trainer/learning/ppo_rollout.h"

namespace vpf::trainer {
namespace {

// A step of `env` in `episode` whose pixels and reward carry `tag`.
void add_step(RolloutBuffer& buffer, uint32_t env, uint32_t episode, uint32_t step, float tag,
              StepEnd end = StepEnd::none) {
  Transition t;
  t.env_index = env;
  t.episode = episode;
  t.step = step;
  t.action = {tag, -tag};
  t.value = tag * 10;
  std::vector<uint8_t> pixels(kImageBytes, static_cast<uint8_t>(tag));
  buffer.add(t, pixels.data(), tag, 0.001f * tag, end);
}

TEST(RolloutBuffer, DroppingAnOpenEpisodeKeepsEveryOtherStepAndItsLinks) {
  RolloutBuffer buffer(16, 2);
  add_step(buffer, 0, 0, 0, 1);                     // env 0, episode 0 (will end)
  add_step(buffer, 1, 4, 0, 2);                     // env 1, episode 4 (stays open: dropped)
  add_step(buffer, 0, 0, 1, 3, StepEnd::terminal);  // env 0 ends episode 0
  add_step(buffer, 1, 4, 1, 4);
  add_step(buffer, 0, 1, 0, 5);  // env 0, episode 1 (open, kept)
  ASSERT_EQ(buffer.size(), 5);

  EXPECT_EQ(buffer.drop_open_episode(1), 2);
  ASSERT_EQ(buffer.size(), 3);
  EXPECT_EQ(std::vector<float>(buffer.rewards().begin(), buffer.rewards().begin() + buffer.size()),
            (std::vector<float>{1, 3, 5}));
  EXPECT_EQ(buffer.pixels()[1 * kImageBytes], 3);
  EXPECT_EQ(buffer.pixels()[2 * kImageBytes + kImageBytes - 1], 5);
  EXPECT_FLOAT_EQ(buffer.values()[2], 50);
  EXPECT_FLOAT_EQ(buffer.actions()[2 * kActionDims + 1], -5);
  EXPECT_EQ(buffer.next_in_episode()[0], 1);  // env 0's episode 0: step 0 -> step 1
  EXPECT_EQ(buffer.next_in_episode()[1], -1);
  EXPECT_EQ(buffer.last_of_env(0), 2);
  EXPECT_EQ(buffer.last_of_env(1), -1);

  // It fills on: env 0's open episode still links, and env 1 starts afresh.
  add_step(buffer, 0, 1, 1, 6);
  EXPECT_EQ(buffer.next_in_episode()[2], 3);
  add_step(buffer, 1, 0, 0, 7);  // a restarted env numbers its episodes from 0
  EXPECT_EQ(buffer.last_of_env(1), 4);
  EXPECT_EQ(buffer.next_in_episode()[4], -1);
}

TEST(RolloutBuffer, NothingToDropWhenTheEnvsLastEpisodeEnded) {
  RolloutBuffer buffer(4, 1);
  add_step(buffer, 0, 0, 0, 1, StepEnd::truncated);
  EXPECT_EQ(buffer.drop_open_episode(0), 0);
  EXPECT_EQ(buffer.size(), 1);
  RolloutBuffer empty(4, 1);
  EXPECT_EQ(empty.drop_open_episode(0), 0);
}

}  // namespace
}  // namespace vpf::trainer
