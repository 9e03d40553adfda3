// Demo budgets: the profiles, and `--sl-half-epochs` / `--ppo-epochs` on top of them.
#include <gtest/gtest.h>

#include "demo/demo_profile.h"
#include "pipeline/cpu_features.h"
#include "pipeline/errors.h"

namespace vpf::demo {
namespace {

TEST(DemoProfile, PaperIsTheSpecAndNamesSayTheBudget) {
  const DemoProfile paper = profile_named("paper");
  EXPECT_EQ(paper.sl_half_epochs, 250);
  EXPECT_EQ(paper.ppo_epochs, 250);
  EXPECT_EQ(paper.eval_runs, 10);
  EXPECT_EQ(sl_only_label(paper), "SL-500");
  EXPECT_EQ(hybrid_name(paper), "hybrid_sl250_ppo250");
  EXPECT_THROW(profile_named("fast"), UsageError);
}

TEST(DemoProfile, OverridesChangeBudgetsNamesAndEstimates) {
  DemoProfile p = profile_named("quick");
  const double sl_s = p.sl_s, ppo_s = p.ppo_s;
  override_budgets(p, 24, 0);  // PPO stays the profile's
  EXPECT_EQ(p.sl_half_epochs, 24);
  EXPECT_EQ(p.ppo_epochs, 12);
  EXPECT_DOUBLE_EQ(p.sl_s, 2 * sl_s);
  EXPECT_DOUBLE_EQ(p.ppo_s, ppo_s);
  EXPECT_EQ(sl_only_label(p), "SL-48");
  EXPECT_EQ(hybrid_label(p), "Hybrid-24+12");
  EXPECT_THROW(override_budgets(p, -1, 0), UsageError);
  EXPECT_THROW(override_budgets(p, 0, 1000000), UsageError);
  EXPECT_EQ(p.sl_half_epochs, 24);  // a refused override changes nothing
}

TEST(DemoProfile, StudyHasFiveSeedsAndPpoArgsAddToTheProfile) {
  DemoProfile study = profile_named("study");
  const DemoProfile quick = profile_named("quick");
  EXPECT_EQ(study.seeds, 5);
  EXPECT_EQ(quick.seeds, 1);
  EXPECT_EQ(study.sl_half_epochs, quick.sl_half_epochs);  // quick's budgets per seed
  // ... and every policy on 3 unseen paths x 2 workbenches + the test path on unseen benches.
  ASSERT_EQ(study.extra_cells.size(), 7u);
  EXPECT_TRUE(quick.extra_cells.empty());
  EXPECT_EQ(study.extra_cells[0].name, "test_unseen");
  EXPECT_EQ(study.extra_cells[1].name, "uturn_drawn");
  EXPECT_TRUE(study.extra_cells[1].sim_args.empty());
  EXPECT_EQ(study.extra_cells[2].sim_args,
            (std::vector<std::string>{"--randomise", "--noise", "8", "--seed", "100001"}));
  override_seeds(study, 3);
  EXPECT_EQ(study.seeds, 3);
  override_seeds(study, 0);  // 0 keeps the profile's
  EXPECT_EQ(study.seeds, 3);
  EXPECT_THROW(override_seeds(study, 51), UsageError);
  override_seeds(study, 4, 6);  // extend a study: seeds 6..9
  EXPECT_EQ(study.seeds, 4);
  EXPECT_EQ(study.first_seed, 6);
  EXPECT_THROW(override_seeds(study, 2, 0), UsageError);
  DemoProfile smoke = profile_named("smoke");
  add_ppo_args(smoke, " --noise-m 0.005  --actor-lr 1e-5 ");
  ASSERT_GE(smoke.ppo_extra_args.size(), 4u);
  const std::vector<std::string> tail(smoke.ppo_extra_args.end() - 4, smoke.ppo_extra_args.end());
  EXPECT_EQ(tail, (std::vector<std::string>{"--noise-m", "0.005", "--actor-lr", "1e-5"}));  // after the profile's
  EXPECT_THROW(add_ppo_args(smoke, "--epochs 3"), UsageError);                              // the demo sets it
  EXPECT_THROW(add_ppo_args(smoke, "--seed=4"), UsageError);
  // --collect-args: after the recipe's own, and a recipe set later does not drop them.
  DemoProfile collecting = profile_named("quick");
  add_collect_args(collecting, "--corrective 1  --randomise-cell 0.3");
  set_recipe(collecting, "general");
  EXPECT_EQ(collecting.collect_extra_args, (std::vector<std::string>{"--corrective", "1", "--randomise-cell", "0.3"}));
  EXPECT_THROW(add_collect_args(collecting, "--realism kr6-rsi"), UsageError);
  EXPECT_THROW(add_collect_args(collecting, "--episodes=3"), UsageError);
}

TEST(DemoProfile, GeneralRecipeRandomisesAndAddsCorrectiveSamples) {
  DemoProfile p = profile_named("quick");
  EXPECT_EQ(p.recipe, "paper");
  EXPECT_TRUE(p.collect_sim_args.empty());
  set_recipe(p, "general");
  EXPECT_EQ(p.collect_sim_args, (std::vector<std::string>{"--randomise", "--corrective", "1"}));
  EXPECT_EQ(p.env_sim_args, (std::vector<std::string>{"--randomise"}));
  EXPECT_EQ(p.train_path, "generated");  // a new path per collected episode
  EXPECT_EQ(p.ppo_path, "train");        // PPO's budget is counted in training-path episodes
  EXPECT_EQ(p.collect_episodes, 8u);
  set_recipe(p, "paper");
  EXPECT_TRUE(p.collect_sim_args.empty() && p.env_sim_args.empty());
  EXPECT_EQ(p.train_path, "train");
  EXPECT_EQ(p.collect_episodes, 2u);
  DemoProfile smoke = profile_named("smoke");
  set_recipe(smoke, "general");
  EXPECT_EQ(smoke.train_path, "smoke");
  EXPECT_THROW(set_recipe(p, "fancy"), UsageError);
  EXPECT_EQ(resolved_recipe("auto", true), "general");  // the demo's default in the ideal cell
  EXPECT_EQ(resolved_recipe("auto", false), "paper");   // under --realism
  EXPECT_EQ(resolved_recipe("paper", true), "paper");
}

TEST(DemoProfile, PaperFixedRecipeFixesTheHeadingAndCuesTheActor) {
  DemoProfile p = profile_named("quick");
  set_recipe(p, "paper-fixed");
  EXPECT_EQ(p.camera_args, (std::vector<std::string>{"--heading", "fixed", "--action-frame", "workbench"}));
  EXPECT_EQ(p.sl_extra_args, (std::vector<std::string>{"--direction-cue", "previous-step"}));
  EXPECT_EQ(p.train_path, "train");  // the paper's data otherwise
  EXPECT_TRUE(p.collect_sim_args.empty());
  set_recipe(p, "general");  // a later recipe replaces it entirely
  EXPECT_TRUE(p.camera_args.empty() && p.sl_extra_args.empty());
}

// Native bf16 shortens the estimates; emulated bf16 (no avx512_bf16 or amx_bf16) lengthens
// them by the measured slowdown, so the demo's ETA stays honest on either kind of CPU.
TEST(DemoProfile, Bf16IsPassedOnAndChangesTheEstimatesAsThisCpuRunsIt) {
  DemoProfile p = profile_named("quick");
  EXPECT_EQ(p.precision, "fp32");
  const double sl_s = p.sl_s, ppo_s = p.ppo_s;
  set_precision(p, "bf16");
  EXPECT_EQ(p.precision, "bf16");
  if (cpu_has_native_bf16()) {
    EXPECT_LT(p.sl_s, sl_s);
    EXPECT_LT(p.ppo_s, ppo_s);
  } else {
    EXPECT_DOUBLE_EQ(p.sl_s, sl_s * kEmulatedBf16Slowdown);
    EXPECT_DOUBLE_EQ(p.ppo_s, ppo_s * kEmulatedBf16Slowdown);
  }
  EXPECT_THROW(set_precision(p, "fp16"), UsageError);
  // auto is what this CPU computes natively, resolved before any child starts.
  DemoProfile automatic = profile_named("quick");
  set_precision(automatic, "auto");
  EXPECT_EQ(automatic.precision, cpu_has_native_bf16() ? "bf16" : "fp32");
}

}  // namespace
}  // namespace vpf::demo
