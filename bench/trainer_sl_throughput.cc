// Supervised training throughput of the paper's actor (paper Table I), batch 32, from
// in-memory tensors: the real epoch function (trainer/learning/sl_training.h, with
// brightness augmentation and Adam), in NCHW and channels-last layouts in fp32, and
// channels-last with --precision bf16 (CPU autocast, trainer/nets/precision.h). Printed
// beside the CPU's measured peak: a 2048^3 float GEMM (torch::mm) in the same run,
// so the figure reads as a fraction of what this machine can do; and beside PyTorch
// (Debian's python3-torch, bench/pytorch_actor_sl.py) training the same network the same
// way with the same thread count, when it is installed (scripts/setup.sh bench).
//
// Then the same epochs fed from DDS: a `vpf sim --mode expert` child publishes the training
// path, ExpertCollector pairs observations and expert actions off DDS, and the training
// runs on what arrived; its throughput (collection + training) is compared with training
// from in-memory tensors (goal: >= 90 %).
//
// PyTorch and vpf take turns for --rounds rounds and the medians are printed, with the share
// of CPU time the host stole meanwhile (a shared VM's noise: docs/benchmarks.md).
//
//   vpf_bench_trainer_sl_throughput [--threads N] [--images N] [--epochs N] [--rounds N] [--domain N]

#include <ATen/Parallel.h>
#include <torch/torch.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <map>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "pipeline/cli_args.h"
#include "pipeline/command_main.h"
#include "pipeline/cpu_features.h"
#include "pipeline/participant.h"
#include "tests/integration/child_process.h"
#include "trainer/data/expert_collector.h"
#include "trainer/learning/sl_dataset.h"
#include "trainer/learning/sl_training.h"

namespace {

using vpf::trainer::SlConfig;
using vpf::trainer::SlData;
using vpf::trainer::SlDataset;
using vpf::trainer::SlState;

double seconds_of(const std::function<void()>& f) {
  const auto start = std::chrono::steady_clock::now();
  f();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// Multiply-accumulates of one forward pass, layer by layer from Table I (valid padding).
double actor_forward_flop() {
  const double conv = 60.0 * 60 * 32 * (3 * 25) + 56.0 * 56 * 128 * (32 * 25) + 24.0 * 24 * 128 * (128 * 25) +
                      8.0 * 8 * 32 * (128 * 25);
  const double dense = 2048.0 * 256 + 256.0 * 1024 + 1024.0 * 2;
  return 2.0 * (conv + dense);
}

double gemm_gflops(int repeats) {
  const torch::Tensor a = torch::rand({2048, 2048}), b = torch::rand({2048, 2048});
  torch::mm(a, b);  // warm-up
  const double s = seconds_of([&] {
    for (int i = 0; i < repeats; ++i) torch::mm(a, b);
  });
  return repeats * 2.0 * 2048 * 2048 * 2048 / s / 1e9;
}

// Runs bench/pytorch_actor_sl.py; its lines read "pytorch <layout> <samples/s>".
std::map<std::string, double> pytorch_samples_per_s(int threads, int64_t images, int64_t epochs, bool bf16) {
  std::map<std::string, double> out;
  // Debian's interpreter: python3-torch is installed for it, not for another python3 on PATH.
  const std::string command = "/usr/bin/python3 " + std::string(VPF_SOURCE_DIR) +
                              "/bench/pytorch_actor_sl.py --threads " + std::to_string(threads) + " --images " +
                              std::to_string(images) + " --epochs " + std::to_string(epochs) +
                              (bf16 ? "" : " --no-bf16") + " 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return out;
  char line[512];
  while (std::fgets(line, sizeof line, pipe)) {
    char layout[64];
    double rate = 0;
    if (std::sscanf(line, "pytorch %63s %lf", layout, &rate) == 2) out[layout] = rate;
  }
  if (pclose(pipe) != 0 || out.empty())
    std::printf("(PyTorch baseline not run: python3-torch missing? scripts/setup.sh bench installs it)\n");
  return out;
}

// SL fed from DDS vs from memory: the same data set and epochs, timed both ways.
void dds_fed_vs_memory(uint32_t domain, int64_t epochs) {
  vpf::DdsOptions dds;
  dds.domain_id = domain;
  dds.profiles_file = vpf::default_profiles_file();
  dds.participant_name = "vpf bench sl";
  vpf::Participant participant(dds);
  vpf::trainer::CollectOptions options;
  options.episodes = 1;
  options.quiet = true;
  vpf::trainer::ExpertCollector collector(participant, options);
  const auto start = std::chrono::steady_clock::now();
  vpf::testing::ChildProcess sim(
      "vpf-sim", {"--mode", "expert", "--path", "train", "--quiet", "--domain", std::to_string(domain)});
  const vpf::trainer::ExpertSamples samples = collector.collect();
  const double collect_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  sim.wait(std::chrono::seconds(30));
  const SlDataset all = vpf::trainer::to_dataset(samples);
  const auto [train, test] = vpf::trainer::split_dataset(all, 0.1, 1);
  SlConfig config;
  config.epochs = epochs + 1;
  SlState state(config, vpf::trainer::fit_output_scaling(train));
  const SlData data(train, test, state.scaling);
  vpf::trainer::run_sl_epoch(state, data);  // warm-up, as for the in-memory figure
  double train_s = 0;
  for (int64_t e = 0; e < epochs; ++e) train_s += vpf::trainer::run_sl_epoch(state, data).seconds;
  const double n = static_cast<double>(train.images.size(0)) * epochs;
  std::printf("fed from DDS: %zu pairs collected in %.2f s (training path, vpf sim child); %lld epochs\n",
              samples.size(), collect_s, static_cast<long long>(epochs));
  std::printf("  from memory: %6.1f samples/s; collection + training: %6.1f samples/s = %.1f %% (goal >= 90 %%)\n",
              n / train_s, n / (collect_s + train_s), 100.0 * train_s / (collect_s + train_s));
}

// The median of a few figures (the middle one, or the mean of the middle two).
double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// One measured variant: its trainer state, warmed up once, and its figures per round.
struct Variant {
  std::string name;
  bool channels_last;
  const char* precision;
  std::unique_ptr<SlState> state;
  std::unique_ptr<SlData> data;
  std::vector<double> vpf_rate, pytorch_rate;
};

}  // namespace

int main(int argc, char** argv) {
  return vpf::run_command("vpf_bench_trainer_sl_throughput", [&] {
    vpf::CliArgs args("vpf_bench_trainer_sl_throughput", "SL samples/s of the paper's actor vs the GEMM peak.");
    args.add_option("threads", "N", "libtorch threads", "2");
    args.add_option("images", "N", "training images per epoch (batches of 32)", "320");
    args.add_option("epochs", "N", "timed epochs per layout and round (after one warm-up epoch)", "2");
    args.add_option("rounds", "N", "rounds of PyTorch then vpf, interleaved; medians are reported", "3");
    args.add_option("domain", "N", "DDS domain of the DDS-fed measurement", "214");
    args.add_switch("bf16", "also the bf16 rows where this CPU would emulate bfloat16 (slow)");
    if (!args.parse(argc, argv)) return vpf::kExitOk;
    const int threads = static_cast<int>(args.get_uint("threads"));
    const int64_t images = static_cast<int64_t>(args.get_uint("images"));
    const int64_t epochs = static_cast<int64_t>(args.get_uint("epochs"));
    const int rounds = std::max(1, static_cast<int>(args.get_uint("rounds")));
    at::set_num_threads(threads);
    const double stolen_at_start_ms = vpf::stolen_cpu_ms();
    const auto start = std::chrono::steady_clock::now();

    const double peak_gflops = gemm_gflops(10);
    std::printf("threads %d; peak (2048^3 sgemm, torch::mm): %.1f GFLOP/s\n", threads, peak_gflops);
    const double train_flop = 3.0 * actor_forward_flop();  // forward + backward (2x) per sample
    std::printf("actor: %.3f GFLOP forward, ~%.2f GFLOP per training sample\n", actor_forward_flop() / 1e9,
                train_flop / 1e9);

    torch::manual_seed(1);
    const SlDataset train{torch::randint(0, 256, {images, 64, 64, 3}, torch::kUInt8),
                          torch::rand({images, 2}, torch::kFloat64) * 0.02, torch::Tensor()};
    const SlDataset test{train.images.narrow(0, 0, 32), train.labels_m.narrow(0, 0, 32), torch::Tensor()};
    // Emulated bf16 is ~24x slower than fp32 (and under scripts/as_cpu.sh avx2 oneDNN has no
    // bf16 kernel at all): the bf16 rows run where it is native, or when asked for.
    const bool bf16 = vpf::cpu_has_native_bf16() || args.get_switch("bf16");
    if (!bf16) std::printf("bf16 rows skipped: %s (--bf16 runs them)\n", vpf::native_bf16_reason().c_str());
    std::vector<Variant> variants;
    variants.push_back({"NCHW", false, "fp32", nullptr, nullptr, {}, {}});
    variants.push_back({"channels-last", true, "fp32", nullptr, nullptr, {}, {}});
    if (bf16) variants.push_back({"channels-last-bf16", true, "bf16", nullptr, nullptr, {}, {}});
    for (Variant& v : variants) {
      SlConfig config;
      config.channels_last = v.channels_last;
      config.precision = v.precision;
      config.epochs = 1 + epochs * rounds;
      v.state = std::make_unique<SlState>(config, vpf::trainer::fit_output_scaling(train));
      v.data = std::make_unique<SlData>(train, test, v.state->scaling);
      vpf::trainer::run_sl_epoch(*v.state, *v.data);  // warm-up: oneDNN primitive caches
    }
    // The two sides take turns, round after round, so that a noisy spell of a shared machine
    // falls on both; each round's ratio compares neighbours in time.
    bool have_pytorch = true;
    for (int round = 0; round < rounds; ++round) {
      const std::map<std::string, double> pytorch =
          have_pytorch ? pytorch_samples_per_s(threads, images, epochs, bf16) : std::map<std::string, double>{};
      have_pytorch = !pytorch.empty();
      for (Variant& v : variants) {
        double train_s = 0;
        for (int64_t e = 0; e < epochs; ++e) train_s += vpf::trainer::run_sl_epoch(*v.state, *v.data).seconds;
        v.vpf_rate.push_back(epochs * images / train_s);
        const auto py = pytorch.find(v.name);
        if (py != pytorch.end() && py->second > 0) v.pytorch_rate.push_back(py->second);
      }
      std::printf("round %d of %d done\n", round + 1, rounds);
    }
    std::printf("medians of %d rounds (min-max of the per-round ratio):\n", rounds);
    std::map<std::string, double> vpf_median;
    for (const Variant& v : variants) {
      const double rate = median(v.vpf_rate);
      vpf_median[v.name] = rate;
      std::printf("%-18s batch 32: %6.1f samples/s (epoch incl. test pass), %5.1f GFLOP/s = %4.1f %% of peak\n",
                  v.name.c_str(), rate, rate * train_flop / 1e9, 100.0 * rate * train_flop / 1e9 / peak_gflops);
      if (v.pytorch_rate.size() != v.vpf_rate.size()) continue;
      std::vector<double> ratios;
      for (size_t r = 0; r < v.vpf_rate.size(); ++r) ratios.push_back(v.vpf_rate[r] / v.pytorch_rate[r]);
      std::printf("%-18s PyTorch:  %6.1f samples/s  -> vpf / PyTorch = %.2fx (%.2f-%.2f)\n", "", median(v.pytorch_rate),
                  median(ratios), *std::min_element(ratios.begin(), ratios.end()),
                  *std::max_element(ratios.begin(), ratios.end()));
    }
    if (bf16)
      std::printf("bf16 / fp32 (vpf, channels-last): %.2fx\n",
                  vpf_median["channels-last-bf16"] / vpf_median["channels-last"]);
    if (have_pytorch) {
      // Per round: each side's fastest fp32 layout, then the median of their ratio.
      std::vector<double> ratios, best_py_rates, best_vpf_rates;
      for (int r = 0; r < rounds; ++r) {
        double best_py = 0, best_vpf = 0;
        for (const Variant& v : variants) {
          best_vpf = std::max(best_vpf, v.vpf_rate[r]);
          if (std::string(v.precision) == "fp32" && v.pytorch_rate.size() == v.vpf_rate.size())
            best_py = std::max(best_py, v.pytorch_rate[r]);
        }
        if (best_py <= 0) continue;
        ratios.push_back(best_vpf / best_py);
        best_py_rates.push_back(best_py);
        best_vpf_rates.push_back(best_vpf);
      }
      if (!ratios.empty())
        std::printf(
            "PyTorch's fastest fp32 layout: %.1f samples/s; vpf's fastest: %.1f = %.2fx (%.2f-%.2f; goal >= %s)\n",
            median(best_py_rates), median(best_vpf_rates), median(ratios),
            *std::min_element(ratios.begin(), ratios.end()), *std::max_element(ratios.begin(), ratios.end()),
            bf16 ? "1.5x with bf16" : "1.0x in fp32");
    }
    dds_fed_vs_memory(static_cast<uint32_t>(args.get_uint("domain")), epochs);
    // Steal: CPU time the hypervisor gave to someone else. Above a few per cent the figures say
    // more about the host's other tenants than about this code.
    const double wall_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    const double steal_percent = 100.0 * (vpf::stolen_cpu_ms() - stolen_at_start_ms) /
                                 (wall_ms * std::max(1u, std::thread::hardware_concurrency()));
    std::printf("host steal during the run: %.1f %% of the CPU time%s\n", steal_percent,
                steal_percent > 2 ? " (a noisy host: repeat when it is quieter)" : "");
    return vpf::kExitOk;
  });
}
