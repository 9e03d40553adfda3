// The actor's direction cue: the formula by hand, the cue of each supervised sample (on-path
// and corrective), the actor that takes it, and that SL with it learns which way to go where
// the image cannot say.
#include <gtest/gtest.h>

#include <ATen/Parallel.h>
#include <torch/torch.h>

#include <cmath>

#include "pipeline/errors.h"
#include "sim_publisher/env/messages.h"
#include "trainer/data/direction_cue.h"
#include "trainer/learning/checkpoint.h"
#include "trainer/learning/sl_training.h"
#include "trainer/nets/image_input.h"

namespace vpf::trainer {
namespace {

TEST(TrainerDirectionCue, IsTheUnitDirectionOfThePreviousStep) {
  const DirectionCue c = direction_cue(0.003, -0.004);  // a 3-4-5 step of 5 mm
  EXPECT_FLOAT_EQ(c[0], 0.6f);
  EXPECT_FLOAT_EQ(c[1], -0.8f);
  const DirectionCue long_step = direction_cue(0.03, -0.04);  // the length does not matter
  EXPECT_FLOAT_EQ(long_step[0], 0.6f);
  EXPECT_FLOAT_EQ(long_step[1], -0.8f);
  // No previous step, one too short to have a direction (< 0.1 mm), or a non-finite one: zeros.
  for (const DirectionCue& zero : {direction_cue(0, 0), direction_cue(5e-5, 5e-5), direction_cue(NAN, 0.01)}) {
    EXPECT_EQ(zero[0], 0.0f);
    EXPECT_EQ(zero[1], 0.0f);
  }
  const DirectionCue turned = rotated({1.0f, 0.0f}, M_PI / 2);  // counter-clockwise
  EXPECT_NEAR(turned[0], 0.0f, 1e-7);
  EXPECT_NEAR(turned[1], 1.0f, 1e-7);
  const DirectionCue back = rotated(c, -M_PI);
  EXPECT_NEAR(back[0], -0.6f, 1e-6);
  EXPECT_NEAR(back[1], 0.8f, 1e-6);
}

TEST(TrainerDirectionCue, NamesParseAndBadOnesNameWhere) {
  EXPECT_EQ(parse_cue_kind("none", "x"), CueKind::none);
  EXPECT_EQ(parse_cue_kind("previous-step", "x"), CueKind::previous_step);
  EXPECT_EQ(cue_dims(CueKind::none), 0);
  EXPECT_EQ(cue_dims(CueKind::previous_step), 2);
  try {
    parse_cue_kind("last-image", "a.ckpt (config)");
    FAIL() << "unknown cue accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("a.ckpt (config)"), std::string::npos) << e.what();
  }
}

// Episode 1 of env 0: three on-path steps along +x, +y, -x (1 cm each), two corrective
// samples per step; episode 2: two steps along -y, no corrective samples.
ExpertSamples two_episodes() {
  ExpertSamples s;
  const auto add = [&](uint32_t episode, uint32_t step, double dx, double dy) {
    s.keys.push_back({0, episode, step});
    s.action_m.push_back({dx, dy});
  };
  add(1, 0, 0.01, 0);
  add(1, 1, 0, 0.01);
  add(1, 2, -0.01, 0);
  for (uint32_t k = 0; k < 6; ++k) add(1, sim::kCorrectiveStepBase + k, 0.002, 0.002);  // step k / 2
  add(2, 0, 0, -0.01);
  add(2, 1, 0, -0.01);
  s.pixels.assign(s.keys.size() * kImageBytes, 0);
  return s;
}

TEST(TrainerDirectionCue, EverySampleGetsTheStepBeforeIt) {
  const std::vector<DirectionCue> cues = previous_step_cues(two_episodes());
  const std::vector<DirectionCue> expected = {
      {0, 0}, {1, 0}, {0, 1},                          // on-path: nothing before step 0, then the last step's way
      {0, 0}, {0, 0}, {1, 0}, {1, 0}, {0, 1}, {0, 1},  // corrective: that of the step they were drawn beside
      {0, 0}, {0, -1}};                                // a new episode starts without one
  ASSERT_EQ(cues.size(), expected.size());
  for (size_t i = 0; i < cues.size(); ++i) {
    EXPECT_FLOAT_EQ(cues[i][0], expected[i][0]) << "sample " << i;
    EXPECT_FLOAT_EQ(cues[i][1], expected[i][1]) << "sample " << i;
  }
  const SlDataset set = to_dataset(two_episodes());
  ASSERT_EQ(set.cues.sizes(), (std::vector<int64_t>{11, 2}));
  EXPECT_FLOAT_EQ(set.cues[1][0].item<float>(), 1.0f);
  EXPECT_FLOAT_EQ(set.cues[10][1].item<float>(), -1.0f);
}

TEST(TrainerDirectionCue, TheActorJoinsItBeforeTheDenseLayers) {
  torch::manual_seed(5);
  Actor plain, cued(kCueDims);
  EXPECT_EQ(plain->cue_dims(), 0);
  EXPECT_EQ(cued->named_parameters()["layers.dense1.weight"].sizes(), (std::vector<int64_t>{256, 2048 + kCueFeatures}));
  EXPECT_EQ(cued->named_parameters()["cue.dense.weight"].sizes(), (std::vector<int64_t>{kCueFeatures, 2}));
  EXPECT_EQ(plain->named_parameters().size(), cued->named_parameters().size() - 2) << "Table I plus the cue's layer";
  cued->eval();
  const torch::Tensor x = torch::rand({2, 3, 64, 64});
  const torch::Tensor ahead = torch::tensor({1.0f, 0.0f, 1.0f, 0.0f}).reshape({2, 2});
  const torch::Tensor back = torch::tensor({-1.0f, 0.0f, -1.0f, 0.0f}).reshape({2, 2});
  const torch::Tensor a = cued->forward(x, ahead), b = cued->forward(x, back);
  ASSERT_EQ(a.sizes(), (std::vector<int64_t>{2, 2}));
  EXPECT_GT((a - b).abs().max().item<float>(), 1e-6f) << "the cue must reach the output";
}

// One image, two labels: +1 cm in x when the previous step went +x, -1 cm when it went -x
// (the fixed-heading ambiguity, reduced to its core). Only the cue can tell them apart.
SlData ambiguous_data(int64_t n = 20) {
  SlDataset all;
  all.images = torch::full({n, 64, 64, 3}, 120, torch::kUInt8);
  all.labels_m = torch::zeros({n, 2}, torch::kFloat64);
  all.cues = torch::zeros({n, 2}, torch::kFloat32);
  for (int64_t i = 0; i < n; ++i) {
    const double way = i % 2 ? 1.0 : -1.0;
    all.labels_m[i][0] = 0.01 * way;
    all.labels_m[i][1] = 0.001 * (i % 5);
    all.cues[i][0] = static_cast<float>(way);
  }
  const auto [train, test] = split_dataset(all, 0.2, 3);
  return SlData(train, test, fit_output_scaling(train));
}

TEST(TrainerDirectionCue, SlTeachesTheActorWhichWayTheCueSays) {
  at::set_num_threads(1);
  const SlData data = ambiguous_data();
  SlConfig c;
  c.epochs = 6;
  c.batch_size = 2;  // 48 small steps: enough to see the cue learnt, a few seconds
  c.seed = 2;
  c.direction_cue = "previous-step";
  SlState state(c, fit_output_scaling(data.train));
  const torch::Tensor image = images_to_input(data.train.images.narrow(0, 0, 1), c.channels_last);
  const auto dx_gap = [&] {  // normalised dx when the last step went +x, minus when it went -x
    torch::NoGradGuard no_grad;
    state.actor->eval();
    const float ahead = state.actor->forward(image, torch::tensor({1.0f, 0.0f}).reshape({1, 2}))[0][0].item<float>();
    const float back = state.actor->forward(image, torch::tensor({-1.0f, 0.0f}).reshape({1, 2}))[0][0].item<float>();
    return ahead - back;
  };
  const float before = dx_gap();
  train_supervised(state, data);
  const float after = dx_gap();
  // The labels are +-1 in normalised units: the gap heads for 2; untrained it is ~0.
  EXPECT_LT(std::abs(before), 0.1f);
  EXPECT_GT(after, 0.3f) << "before " << before;
}

TEST(TrainerDirectionCue, CheckpointsKeepTheCueAndItsWeights) {
  const SlData data = ambiguous_data();
  SlConfig c;
  c.epochs = 1;
  c.batch_size = 16;
  c.direction_cue = "previous-step";
  c.cue_jitter_deg = 12.5;
  SlState state(c, fit_output_scaling(data.train));
  train_supervised(state, data);
  const std::string file = ::testing::TempDir() + "/vpf_cue.ckpt";
  save_sl_checkpoint(file, state);
  const std::unique_ptr<SlState> loaded = load_sl_checkpoint(file);
  EXPECT_EQ(loaded->config.direction_cue, "previous-step");
  EXPECT_DOUBLE_EQ(loaded->config.cue_jitter_deg, 12.5);
  EXPECT_EQ(loaded->actor->cue_dims(), kCueDims);
  EXPECT_TRUE(torch::equal(loaded->actor->named_parameters()["layers.dense1.weight"],
                           state.actor->named_parameters()["layers.dense1.weight"]));
  // A config with an unknown cue or jitter out of range is one clear error naming the file.
  EXPECT_THROW(sl_config_from_text("direction_cue = last-image\n", "x.ckpt"), InputError);
  EXPECT_THROW(sl_config_from_text("cue_jitter_deg = 120\n", "x.ckpt"), InputError);
  EXPECT_EQ(sl_config_from_text("epochs = 3\n", "old.ckpt").direction_cue, "none") << "older checkpoints: no cue";
}

}  // namespace
}  // namespace vpf::trainer
