// Checkpoints: save/load gives identical weights and optimiser state; a run resumed
// from epoch k continues exactly as the uninterrupted run; bad files give one clear
// InputError naming the file.
#include <gtest/gtest.h>

#include <ATen/Parallel.h>
#include <torch/torch.h>

#include <filesystem>
#include <fstream>

#include "pipeline/errors.h"
#include "tests/unit/native_bf16.h"
#include "trainer/learning/checkpoint.h"
#include "trainer/learning/sl_training.h"

namespace vpf::trainer {
namespace {

std::string temp_file(const std::string& name) { return ::testing::TempDir() + "/vpf_trainer_ckpt_" + name; }

// A small random data set: checkpoints do not care what the images show.
SlData tiny_data() {
  torch::manual_seed(11);
  SlDataset all{torch::randint(0, 256, {24, 64, 64, 3}, torch::kUInt8), torch::rand({24, 2}, torch::kFloat64) * 0.02,
                torch::Tensor()};
  const auto [train, test] = split_dataset(all, 0.25, 5);
  return SlData(train, test, fit_output_scaling(train));
}

SlConfig tiny_config(int64_t epochs) {
  SlConfig c;
  c.epochs = epochs;
  c.batch_size = 8;
  c.seed = 9;
  return c;
}

void expect_same_weights(Actor& a, Actor& b) {
  const auto pa = a->named_parameters(), pb = b->named_parameters();
  ASSERT_EQ(pa.size(), pb.size());
  for (size_t i = 0; i < pa.size(); ++i)
    EXPECT_TRUE(torch::equal(pa[i].value().contiguous(), pb[i].value().contiguous())) << pa[i].key();
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no InputError)";
}

class TrainerCheckpoint : public ::testing::Test {
 protected:
  void SetUp() override { at::set_num_threads(1); }  // bit-exact comparisons
};

TEST_F(TrainerCheckpoint, SaveLoadKeepsEverything) {
  const SlData data = tiny_data();
  SlState state(tiny_config(2), fit_output_scaling(data.train));
  train_supervised(state, data);
  const std::string file = temp_file("roundtrip.ckpt");
  save_sl_checkpoint(file, state);
  EXPECT_FALSE(std::filesystem::exists(file + ".tmp"));

  std::unique_ptr<SlState> loaded = load_sl_checkpoint(file);
  EXPECT_EQ(loaded->epochs_done, 2);
  EXPECT_EQ(loaded->config.seed, 9u);
  EXPECT_EQ(to_text(loaded->config), to_text(state.config));
  EXPECT_EQ(loaded->scaling.to_values(), state.scaling.to_values());
  expect_same_weights(state.actor, loaded->actor);
  // Adam's moments came back too: one more identical step from both gives identical weights.
  state.config.epochs = loaded->config.epochs = 3;
  run_sl_epoch(state, data);
  run_sl_epoch(*loaded, data);
  expect_same_weights(state.actor, loaded->actor);
}

// In both precisions: a bf16 run stores fp32 master weights and its precision, and its
// resumed run continues exactly as the uninterrupted one.
class TrainerCheckpointResume : public TrainerCheckpoint, public ::testing::WithParamInterface<const char*> {
 protected:
  SlConfig config(int64_t epochs) const {
    SlConfig c = tiny_config(epochs);
    c.precision = GetParam();
    return c;
  }
};

TEST_P(TrainerCheckpointResume, ResumeContinuesExactlyAtTheStoredEpoch) {
  if (std::string(GetParam()) == "bf16") {
    VPF_SKIP_UNLESS_NATIVE_BF16();
  }
  const SlData data = tiny_data();
  SlState straight(config(4), fit_output_scaling(data.train));
  std::vector<double> straight_losses;
  train_supervised(straight, data,
                   {[&](const SlEpochStats& s, SlState&) { straight_losses.push_back(s.test_loss); }, {}});

  SlState first(config(2), fit_output_scaling(data.train));
  train_supervised(first, data);
  const std::string file = temp_file(std::string("resume_") + GetParam() + ".ckpt");
  save_sl_checkpoint(file, first);
  std::unique_ptr<SlState> resumed = load_sl_checkpoint(file);
  EXPECT_EQ(resumed->config.precision, GetParam());
  for (const auto& p : resumed->actor->parameters()) EXPECT_EQ(p.scalar_type(), torch::kFloat32);
  resumed->config.epochs = 4;
  std::vector<int64_t> epochs_run;
  std::vector<double> resumed_losses;
  train_supervised(*resumed, data,
                   {[&](const SlEpochStats& s, SlState&) {
                      epochs_run.push_back(s.epoch);
                      resumed_losses.push_back(s.test_loss);
                    },
                    {}});
  EXPECT_EQ(epochs_run, (std::vector<int64_t>{2, 3}));
  EXPECT_EQ(resumed->epochs_done, 4);
  expect_same_weights(straight.actor, resumed->actor);
  ASSERT_EQ(straight_losses.size(), 4u);
  EXPECT_DOUBLE_EQ(resumed_losses[1], straight_losses[3]);
}

INSTANTIATE_TEST_SUITE_P(Precisions, TrainerCheckpointResume, ::testing::Values("fp32", "bf16"));

TEST_F(TrainerCheckpoint, BadFilesGiveOneClearErrorNamingTheFile) {
  const SlData data = tiny_data();
  SlState state(tiny_config(1), fit_output_scaling(data.train));
  const std::string good = temp_file("good.ckpt");
  save_sl_checkpoint(good, state);
  std::ifstream in(good, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto write = [](const std::string& file, const std::string& content) {
    std::ofstream(file, std::ios::binary | std::ios::trunc) << content;
    return file;
  };

  const std::string missing = temp_file("missing.ckpt");
  EXPECT_NE(error_of([&] { load_sl_checkpoint(missing); }).find(missing), std::string::npos);

  const std::string truncated = write(temp_file("truncated.ckpt"), bytes.substr(0, bytes.size() / 2));
  const std::string e_trunc = error_of([&] { load_sl_checkpoint(truncated); });
  EXPECT_NE(e_trunc.find(truncated), std::string::npos) << e_trunc;
  EXPECT_NE(e_trunc.find("truncated"), std::string::npos) << e_trunc;

  std::string flipped = bytes;
  flipped[flipped.size() / 2] ^= 0x5a;
  const std::string corrupt = write(temp_file("corrupt.ckpt"), flipped);
  const std::string e_corrupt = error_of([&] { load_sl_checkpoint(corrupt); });
  EXPECT_NE(e_corrupt.find(corrupt), std::string::npos) << e_corrupt;
  EXPECT_NE(e_corrupt.find("corrupt"), std::string::npos) << e_corrupt;

  const std::string other = write(temp_file("other.ckpt"), "epoch,loss\n1,2\n");
  EXPECT_NE(error_of([&] { load_sl_checkpoint(other); }).find("not a vpf checkpoint"), std::string::npos);

  // A valid file of another network: no critic in it, or an actor with other layer shapes
  // (torch alone would load it by silently resizing the tensors).
  Critic critic;
  EXPECT_NE(error_of([&] { load_checkpoint(good, state.actor, nullptr, &critic); }).find("holds no critic"),
            std::string::npos);
  const std::string wrong = temp_file("wrong_network.ckpt");
  {
    Actor narrower;
    narrower->named_parameters()["layers.conv1.weight"].set_data(torch::zeros({16, 3, 5, 5}));
    torch::optim::Adam adam(narrower->parameters());
    save_checkpoint(wrong, read_checkpoint_info(good), narrower, adam);
  }
  const std::string e_net = error_of([&] { load_sl_checkpoint(wrong); });
  EXPECT_NE(e_net.find(wrong), std::string::npos) << e_net;
  EXPECT_NE(e_net.find("different network"), std::string::npos) << e_net;
}

}  // namespace
}  // namespace vpf::trainer
