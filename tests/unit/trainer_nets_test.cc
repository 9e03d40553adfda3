// The actor (paper Table I) and critic (Table III): every layer's output shape and
// parameter count, against counts worked out by hand from the tables.
#include <gtest/gtest.h>

#include <torch/torch.h>

#include "pipeline/cpu_features.h"
#include "pipeline/errors.h"
#include "tests/unit/native_bf16.h"
#include "trainer/nets/actor_net.h"
#include "trainer/nets/critic_net.h"
#include "trainer/nets/image_input.h"
#include "trainer/nets/network_summary.h"
#include "trainer/nets/precision.h"

namespace vpf::trainer {
namespace {

// conv: in * k * k * out + out; dense: in * out + out.
constexpr int64_t conv(int64_t in, int64_t k, int64_t out) { return in * k * k * out + out; }
constexpr int64_t dense(int64_t in, int64_t out) { return in * out + out; }

struct Expected {
  const char* name;
  std::vector<int64_t> shape;
  int64_t parameters;
};

void expect_layers(const NetworkSummary& s, const std::vector<Expected>& expected) {
  ASSERT_EQ(s.layers.size(), expected.size()) << format_summary(s);
  int64_t total = 0;
  for (size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(s.layers[i].name, expected[i].name);
    EXPECT_EQ(s.layers[i].output_shape, expected[i].shape) << s.layers[i].name;
    EXPECT_EQ(s.layers[i].parameters, expected[i].parameters) << s.layers[i].name;
    total += expected[i].parameters;
  }
  EXPECT_EQ(s.total_parameters, total);
}

TEST(TrainerNets, ActorMatchesTableOne) {
  const NetworkSummary s = summarise_actor();
  expect_layers(s, {{"conv1", {32, 60, 60}, conv(3, 5, 32)},  // 2 432
                    {"relu1", {32, 60, 60}, 0},
                    {"conv2", {128, 56, 56}, conv(32, 5, 128)},  // 102 528
                    {"relu2", {128, 56, 56}, 0},
                    {"pool2", {128, 28, 28}, 0},
                    {"conv3", {128, 24, 24}, conv(128, 5, 128)},  // 409 728
                    {"relu3", {128, 24, 24}, 0},
                    {"pool3", {128, 12, 12}, 0},
                    {"conv4", {32, 8, 8}, conv(128, 5, 32)},  // 102 432
                    {"relu4", {32, 8, 8}, 0},
                    {"flatten", {2048}, 0},               // paper: 8 * 8 * 32
                    {"dense1", {256}, dense(2048, 256)},  // 524 544
                    {"relu5", {256}, 0},
                    {"dense2", {1024}, dense(256, 1024)},  // 263 168
                    {"relu6", {1024}, 0},
                    {"dense3", {2}, dense(1024, 2)},  // 2 050
                    {"tanh", {2}, 0}});
  EXPECT_EQ(s.total_parameters, 1'406'882);
}

TEST(TrainerNets, CriticMatchesTableThree) {
  const NetworkSummary s = summarise_critic();
  expect_layers(s, {{"conv1", {32, 62, 62}, conv(3, 3, 32)},  // 896
                    {"relu1", {32, 62, 62}, 0},
                    {"pool1", {32, 31, 31}, 0},
                    {"conv2", {32, 29, 29}, conv(32, 3, 32)},  // 9 248
                    {"relu2", {32, 29, 29}, 0},
                    {"pool2", {32, 14, 14}, 0},
                    {"conv3", {32, 12, 12}, conv(32, 3, 32)},  // 9 248
                    {"relu3", {32, 12, 12}, 0},
                    {"pool3", {32, 6, 6}, 0},
                    {"flatten", {1152}, 0},
                    {"dense1", {128}, dense(1152, 128)},  // 147 584
                    {"relu4", {128}, 0},
                    {"dense2", {1}, dense(128, 1)}});  // 129
  EXPECT_EQ(s.total_parameters, 167'105);
}

TEST(TrainerNets, ActorOutputIsBoundedAndFormatIndependent) {
  torch::manual_seed(3);
  Actor actor;
  actor->eval();
  const torch::Tensor pixels = torch::randint(0, 256, {4, 64, 64, 3}, torch::kUInt8);
  const torch::Tensor out = actor->forward(images_to_input(pixels, false));
  ASSERT_EQ(out.sizes(), (std::vector<int64_t>{4, 2}));
  EXPECT_LT(out.abs().max().item<float>(), 1.0f);
  set_channels_last(*actor, true);
  const torch::Tensor out_cl = actor->forward(images_to_input(pixels, true));
  EXPECT_TRUE(torch::allclose(out, out_cl, 1e-4, 1e-5));
}

TEST(TrainerNets, Bf16AutocastOnlyInsideItsScopeAndCloseToFp32) {
  VPF_SKIP_UNLESS_NATIVE_BF16();
  torch::manual_seed(4);
  Actor actor;
  actor->eval();
  set_channels_last(*actor, true);
  const torch::Tensor x = images_to_input(torch::randint(0, 256, {4, 64, 64, 3}, torch::kUInt8), true);
  const torch::Tensor fp32 = actor->forward(x);
  EXPECT_EQ(fp32.scalar_type(), torch::kFloat32);
  torch::Tensor bf16;
  {
    const AutocastScope outer(Precision::bf16);
    {
      const AutocastScope inner(Precision::fp32);  // fp32 inside bf16: changes nothing
      bf16 = actor->forward(x);
    }
    EXPECT_EQ(actor->forward(x).scalar_type(), torch::kBFloat16);
  }
  EXPECT_EQ(bf16.scalar_type(), torch::kBFloat16);
  EXPECT_EQ(actor->forward(x).scalar_type(), torch::kFloat32) << "autocast must end with its scope";
  for (const torch::Tensor& p : actor->parameters()) EXPECT_EQ(p.scalar_type(), torch::kFloat32);
  // bf16 keeps ~3 significant digits: outputs in [-1, 1] agree to a few 1e-3.
  EXPECT_LT((bf16.to(torch::kFloat32) - fp32).abs().max().item<float>(), 0.02f);
}

// Whatever the CPU: the names, and auto as the CPU computes natively.
TEST(TrainerNets, PrecisionNamesAndAutoFollowTheCpu) {
  EXPECT_EQ(parse_precision("bf16", "precision"), Precision::bf16);
  EXPECT_EQ(precision_name(Precision::fp32), "fp32");
  EXPECT_THROW(parse_precision("fp16", "precision"), UsageError);
  EXPECT_EQ(parse_precision("auto", "precision"), cpu_has_native_bf16() ? Precision::bf16 : Precision::fp32);
}

TEST(TrainerNets, PixelsBecomeNchwInUnitRange) {
  std::vector<uint8_t> rgb(64 * 64 * 3, 0);
  rgb[(2 * 64 + 5) * 3 + 1] = 255;  // row 2, column 5, green
  const torch::Tensor x = images_to_input(pixels_to_tensor(rgb.data(), 1), false);
  ASSERT_EQ(x.sizes(), (std::vector<int64_t>{1, 3, 64, 64}));
  EXPECT_FLOAT_EQ(x[0][1][2][5].item<float>(), 1.0f);
  EXPECT_FLOAT_EQ(x.sum().item<float>(), 1.0f);
}

TEST(TrainerNets, CriticGivesOneValuePerImage) {
  Critic critic;
  const torch::Tensor out = critic->forward(torch::rand({3, 3, 64, 64}));
  EXPECT_EQ(out.sizes(), (std::vector<int64_t>{3, 1}));
}

// The asymmetric critic [ours]: Table III with the state joined after "flatten", so only
// dense1 grows (4 inputs more) and the parameter names stay those image-only checkpoints hold.
TEST(TrainerNets, AsymmetricCriticJoinsTheStateBeforeDense1) {
  torch::manual_seed(3);
  Critic critic(4);
  Critic image_only;
  const auto names = [](torch::nn::Module& m) {
    std::vector<std::string> out;
    for (const auto& p : m.named_parameters()) out.push_back(p.key());
    return out;
  };
  EXPECT_EQ(names(*critic), names(*image_only));
  EXPECT_EQ(critic->named_parameters()["layers.dense1.weight"].sizes(), (std::vector<int64_t>{128, 1152 + 4}));
  int64_t total = 0;
  for (const auto& p : critic->parameters()) total += p.numel();
  EXPECT_EQ(total, 167'105 + 4 * 128);

  torch::NoGradGuard no_grad;
  const torch::Tensor images = torch::rand({3, 3, 64, 64});
  const torch::Tensor state = torch::zeros({3, 4});
  const torch::Tensor v = critic->forward(images, state);
  EXPECT_EQ(v.sizes(), (std::vector<int64_t>{3, 1}));
  const torch::Tensor moved = critic->forward(images, state + torch::tensor({1.0f, 0.0f, 0.0f, 0.0f}));
  EXPECT_GT((moved - v).abs().max().item<float>(), 1e-6f);  // the state reaches the output
  if (cpu_has_native_bf16()) {                              // (bf16 tests run where it is native: native_bf16.h)
    const AutocastScope bf16(Precision::bf16);              // the state joins in the image features' dtype
    EXPECT_EQ(critic->forward(images, state).sizes(), (std::vector<int64_t>{3, 1}));
  }
}

}  // namespace
}  // namespace vpf::trainer
