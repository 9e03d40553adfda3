// PPO environment steps per second including inference: the trainer's rollout loop
// (RolloutCollector + PpoAgent::act, exploration on) driving N `vpf sim --mode env`
// children over DDS on the built-in training path (N = 1, 2, 4, 8 by default), beside the
// bare policy inference rate at batch N and the envs' own rate (the same loop with a policy
// that costs nothing), all measured in the same run. From these it models a farm: N envs on
// hosts with a core each run at min(N x one env's own rate, the best inference rate at a
// batch up to N), the
// trainer's inference being the bound that batching across envs raises. Updates excluded;
// `vpf train ppo` times them (update_s in ppo_log.csv). Prints, no pass/fail.
//   vpf_bench_trainer_ppo_steps [--steps N] [--envs 1,2,4,8] [--threads N] [--domain D]
#include <ATen/Parallel.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <torch/torch.h>

#include "pipeline/cli_args.h"
#include "pipeline/command_main.h"
#include "pipeline/errors.h"
#include "pipeline/participant.h"
#include "trainer/data/expert_samples.h"
#include "trainer/data/rollout_collector.h"
#include "trainer/learning/checkpoint.h"
#include "trainer/learning/ppo_agent.h"
#include "trainer/learning/sl_config.h"

using namespace vpf;
using namespace vpf::trainer;
using Clock = std::chrono::steady_clock;

namespace {

double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

pid_t spawn(const std::vector<std::string>& args) {
  pid_t pid = fork();
  if (pid == 0) {
    std::vector<char*> argv;
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execv(argv[0], argv.data());
    _exit(127);
  }
  return pid;
}

double inference_rate(PpoAgent& agent, const std::vector<uint8_t>& pixels, int64_t batch, int reps) {
  std::mt19937_64 rng(1);
  agent.act(pixels.data(), nullptr, nullptr, batch, 0.02, rng);  // warm-up
  const auto start = Clock::now();
  for (int i = 0; i < reps; ++i) agent.act(pixels.data(), nullptr, nullptr, batch, 0.02, rng);
  return reps * batch / since(start);
}

// `free_policy`: actions of zeros at no cost, to measure what the envs and DDS alone give.
double env_rate(PpoAgent& agent, const std::string& bin, uint32_t domain, int envs, int64_t steps, bool free_policy) {
  std::vector<pid_t> children;
  std::vector<uint32_t> ids;
  for (int k = 0; k < envs; ++k) {
    ids.push_back(static_cast<uint32_t>(k));
    children.push_back(spawn({bin + "/vpf-sim", "--mode", "env", "--env-id", std::to_string(k), "--path", "train",
                              "--domain", std::to_string(domain), "--quiet"}));
  }
  double rate = 0;
  {
    Participant participant(DdsOptions{domain, "vpf_local", default_profiles_file(), "vpf bench", {}});
    EnvDriver driver(participant, ids);
    driver.wait_matched(std::chrono::seconds(20));
    CollectorOptions o;
    o.reset.path = "train";
    o.episode_budget = 1000000;
    RolloutCollector collector(driver, o);
    std::mt19937_64 rng(2);
    const PolicyFn policy = [&](const uint8_t* p, const DirectionCue* cues, const CriticState* states, int64_t n) {
      if (free_policy) return std::vector<PolicyStep>(n);
      const ActBatch a = agent.act(p, cues, states, n, 0.02, rng);
      std::vector<PolicyStep> s(n);
      for (int64_t i = 0; i < n; ++i) s[i] = {a.action[i], a.mean[i], a.action_m[i], a.log_prob[i], a.value[i]};
      return s;
    };
    const ValueFn value = [&](const uint8_t* p, const CriticState* states, int64_t n) {
      if (free_policy) return std::vector<float>(n);
      return agent.values(p, states, n);
    };
    RolloutBuffer warm(16, envs), buffer(steps, envs);
    collector.fill(warm, policy, value, nullptr, nullptr);  // resets answered, caches warm
    const uint64_t before = collector.env_steps();
    const auto start = Clock::now();
    collector.fill(buffer, policy, value, nullptr, nullptr);
    rate = (collector.env_steps() - before) / since(start);
    driver.close_all();
  }
  for (pid_t pid : children) waitpid(pid, nullptr, 0);
  return rate;
}

}  // namespace

int main(int argc, char** argv) {
  return vpf::run_command("vpf_bench_trainer_ppo_steps", [&] {
    vpf::CliArgs args("vpf_bench_trainer_ppo_steps", "PPO env steps/s incl. inference against N env sims over DDS.");
    args.add_option("steps", "N", "measured env steps per case", "300");
    args.add_option("envs", "N,...", "env counts to measure", "1,2,4,8");
    args.add_option("threads", "N", "libtorch threads",
                    std::to_string(std::max(1u, std::thread::hardware_concurrency())));
    args.add_option("domain", "N", "DDS domain of the env sims", "169");
    if (!args.parse(argc, argv)) return vpf::kExitOk;
    std::vector<int> env_counts;
    for (std::stringstream list(args.get("envs")); list.good();) {
      std::string item;
      std::getline(list, item, ',');
      const int n = std::atoi(item.c_str());
      if (n < 1 || n > 64) throw vpf::UsageError("--envs: each count must be in [1, 64], got '" + item + "'");
      env_counts.push_back(n);
    }
    const int64_t steps = static_cast<int64_t>(args.get_uint("steps"));
    const int threads = static_cast<int>(args.get_uint("threads"));
    const uint32_t domain = static_cast<uint32_t>(args.get_uint("domain"));
    at::set_num_threads(threads);
    const std::string bin = std::filesystem::read_symlink("/proc/self/exe").parent_path().string();
    const std::string ckpt =
        (std::filesystem::temp_directory_path() / ("vpf_bench_ppo_" + std::to_string(getpid()) + ".ckpt")).string();
    {  // an untrained actor: the speed does not depend on the weights
      Actor actor;
      torch::optim::Adam adam(actor->parameters());
      CheckpointInfo info;
      info.config_text = to_text(SlConfig{});
      info.scaling = OutputScaling::fit({{0.015, 0.0}, {0.0, 0.015}, {-0.01, 0.01}});
      save_checkpoint(ckpt, info, actor, adam);
    }
    PpoAgent agent(ckpt, false, PpoConfig{});
    std::filesystem::remove(ckpt);
    std::vector<uint8_t> pixels(64 * kImageBytes, 128);
    std::printf(
        "vpf_bench_trainer_ppo_steps: %d libtorch thread(s), %u hardware thread(s), %lld measured steps per case\n",
        threads, std::thread::hardware_concurrency(), static_cast<long long>(steps));
    std::printf("  %4s  %12s  %12s  %14s  %9s  %12s\n", "envs", "inference", "envs alone", "PPO rollout", "of model",
                "model");
    double one_env_alone = 0, best_inference = 0;
    for (int envs : env_counts) {
      const double inference = inference_rate(agent, pixels, envs, std::max(25, 200 / envs));
      const double alone = env_rate(agent, bin, domain, envs, steps, true);
      if (envs == 1 || one_env_alone == 0) one_env_alone = alone / envs;
      const double rollout = env_rate(agent, bin, domain, envs, steps, false);
      // A farm with a core per env: the envs scale, the trainer's batched inference does not
      // (the collector acts on whichever envs are ready: the best batch up to N counts).
      best_inference = std::max(best_inference, inference);
      const double model = std::min(envs * one_env_alone, best_inference);
      std::printf("  %4d  %8.1f st/s  %8.1f st/s  %10.1f st/s  %8.0f%%  %8.1f st/s\n", envs, inference, alone, rollout,
                  100.0 * rollout / model, model);
    }
    std::printf(
        "  inference: actor + critic + noise at batch N (images/s); envs alone: the rollout loop with a\n"
        "  policy that costs nothing; model: min(N x one env alone, best inference at batch <= N), what N hosts with "
        "a\n"
        "  spare core per env would give. On this machine the envs and the trainer share %u threads.\n",
        std::thread::hardware_concurrency());
    return vpf::kExitOk;
  });
}
