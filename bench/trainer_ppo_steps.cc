// PPO environment steps per second including inference: the trainer's rollout loop
// (RolloutCollector + PpoAgent::act, exploration on) driving 1 and 2 `vpf sim --mode env`
// children over DDS on the built-in training path, beside the bare policy inference rate
// (actor + critic forward, batch 1 and 2) measured in the same run. Updates excluded;
// they are timed by `vpf train ppo` itself (update_s in ppo_log.csv). Prints, no pass/fail.
//   vpf_bench_trainer_ppo_steps [--steps N] [--threads N] [--domain D]
#include <ATen/Parallel.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include <torch/torch.h>

#include "pipeline/cli_args.h"
#include "pipeline/command_main.h"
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

double env_rate(PpoAgent& agent, const std::string& bin, uint32_t domain, int envs, int64_t steps) {
  std::vector<pid_t> children;
  std::vector<uint32_t> ids;
  for (int k = 0; k < envs; ++k) {
    ids.push_back(static_cast<uint32_t>(k));
    children.push_back(spawn({bin + "/vpf-sim", "--mode", "env", "--env-id", std::to_string(k), "--path", "train",
                              "--domain", std::to_string(domain), "--quiet"}));
  }
  double rate = 0;
  {
    Participant participant(DdsOptions{domain, "vpf_local", default_profiles_file(), "vpf bench"});
    EnvDriver driver(participant, ids);
    driver.wait_matched(std::chrono::seconds(20));
    CollectorOptions o;
    o.reset.path = "train";
    o.episode_budget = 1000000;
    RolloutCollector collector(driver, o);
    std::mt19937_64 rng(2);
    const PolicyFn policy = [&](const uint8_t* p, const DirectionCue* cues, const CriticState* states, int64_t n) {
      const ActBatch a = agent.act(p, cues, states, n, 0.02, rng);
      std::vector<PolicyStep> s(n);
      for (int64_t i = 0; i < n; ++i) s[i] = {a.action[i], a.mean[i], a.action_m[i], a.log_prob[i], a.value[i]};
      return s;
    };
    const ValueFn value = [&](const uint8_t* p, const CriticState* states, int64_t n) {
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
    vpf::CliArgs args("vpf_bench_trainer_ppo_steps", "PPO env steps/s incl. inference, 1 and 2 env sims over DDS.");
    args.add_option("steps", "N", "measured env steps per case", "300");
    args.add_option("threads", "N", "libtorch threads", std::to_string(std::max(1u, std::thread::hardware_concurrency())));
    args.add_option("domain", "N", "DDS domain of the env sims", "169");
    if (!args.parse(argc, argv)) return vpf::kExitOk;
    const int64_t steps = static_cast<int64_t>(args.get_uint("steps"));
    const int threads = static_cast<int>(args.get_uint("threads"));
    const uint32_t domain = static_cast<uint32_t>(args.get_uint("domain"));
    at::set_num_threads(threads);
    const std::string bin = std::filesystem::read_symlink("/proc/self/exe").parent_path().string();
    const std::string ckpt = (std::filesystem::temp_directory_path() / ("vpf_bench_ppo_" + std::to_string(getpid()) + ".ckpt")).string();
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
    std::vector<uint8_t> pixels(2 * kImageBytes, 128);
    std::printf("vpf_bench_trainer_ppo_steps: %d libtorch thread(s), %lld measured steps per case\n", threads,
                static_cast<long long>(steps));
    const double inf1 = inference_rate(agent, pixels, 1, 100), inf2 = inference_rate(agent, pixels, 2, 50);
    std::printf("  bare inference (actor + critic + noise), batch 1: %7.1f images/s (%.2f ms each)\n", inf1, 1e3 / inf1);
    std::printf("  bare inference (actor + critic + noise), batch 2: %7.1f images/s\n", inf2);
    for (int envs : {1, 2}) {
      const double r = env_rate(agent, bin, domain, envs, steps);
      std::printf("  PPO rollout over DDS, %d env(s): %7.1f env steps/s (%.0f %% of bare batch-%d inference)\n", envs, r,
                  100.0 * r / (envs == 1 ? inf1 : inf2), envs);
    }
    return vpf::kExitOk;
  });
}
