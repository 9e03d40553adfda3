// The action frame a checkpoint learnt, read from its config text (SL's plain lines, PPO's
// "# ppo.*" comments around them), and the refusal of a sim that applies another frame.
#include "trainer/policy/checkpoint_frame.h"

#include <gtest/gtest.h>

#include "pipeline/errors.h"

namespace vpf::policy {
namespace {

TEST(PolicyFrame, ReadsTheFrameOfSlAndPpoConfigs) {
  EXPECT_EQ(action_frame_of("epochs = 500\naction_frame = camera\n", "a.ckpt"), "camera");
  EXPECT_EQ(action_frame_of("# ppo.epochs = 250\nseed = 1\naction_frame = workbench\n# ppo.gamma = 0.99\n", "b.ckpt"),
            "workbench");
  // A commented-out or differently named key is not the frame.
  EXPECT_EQ(action_frame_of("# action_frame = workbench\naction_frame = camera\naction_frames = x\n", "c.ckpt"),
            "camera");
}

TEST(PolicyFrame, MissingOrUnknownFrameNamesTheFile) {
  try {
    action_frame_of("epochs = 500\n", "old.ckpt");
    FAIL() << "no frame accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("old.ckpt"), std::string::npos) << e.what();
  }
  EXPECT_THROW(action_frame_of("action_frame = tool\n", "t.ckpt"), InputError);
}

TEST(PolicyFrame, MismatchTellsWhichFlagToGive) {
  EXPECT_NO_THROW(check_action_frame("camera", true, "a.ckpt"));
  EXPECT_NO_THROW(check_action_frame("workbench", false, "a.ckpt"));
  try {
    check_action_frame("workbench", true, "w.ckpt");
    FAIL() << "mismatch accepted";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("w.ckpt"), std::string::npos) << what;
    EXPECT_NE(what.find("--action-frame workbench"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace vpf::policy

namespace vpf::policy {
namespace {

TEST(PolicyFrame, ReadsTheRealismACheckpointLearntIn) {
  EXPECT_EQ(realism_of("action_frame = camera\n"), "ideal");  // before realism profiles
  EXPECT_EQ(realism_of("action_frame = camera\nrealism = kr6-rsi\n"), "kr6-rsi");
  // A PPO checkpoint: its envs' cell wins over its SL start's.
  EXPECT_EQ(realism_of("realism = ideal\n# ppo.realism = kr6-rsi:delay_s=0.02\n"), "kr6-rsi:delay_s=0.02");
}

}  // namespace
}  // namespace vpf::policy
