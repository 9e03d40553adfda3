#pragma once
// PPO (paper §5) and its command line. Every hyper-parameter is a field of PpoConfig with
// its default and source, and is declared ONCE more, in the option table of
// ppo_config.cc (flag, checkpoint key, help, range): parsing, help, the checkpoint's
// config text and the hybrid command's routing all come from that table.
// paper gives: exploration N(0, 0.02), gamma 0.99, clip 0.2, buffer 1024, minibatch 64,
// Adam, the actor/critic learning-rate schedules, 250 epochs (= episodes, [ours]).
// Everything marked [ours] is a choice the paper leaves open or one measured to be needed.
// Torch-free: train_main.cc and the hybrid command use it.
//
// Exploration: a Gaussian in the normalised (tanh, Eq. 2) action space: u = mu(s) + sigma_d
// eps, mu = the actor's tanh output. paper §5's "N(0, 0.02)" reads either as normalised
// units (noise_sd, the default: 0.2-0.3 mm per step here) or as metres (noise_m = 0.02:
// 20 mm); with noise_m > 0, sigma_d = noise_m / (metres per normalised unit of component d),
// so both components explore the same distance in metres. log_prob is the density of the
// *unclipped* u; the env receives inverse_scaling(clamp(u, -1, 1)) in metres. Acting and
// updating use the same u and sigma, so the ratio is exact (CleanRL's convention).

#include <cstdint>
#include <string>
#include <vector>

#include "pipeline/cli_args.h"

namespace vpf::trainer {

struct PpoConfig {
  // ---- budget and rollout buffer
  int64_t epochs = 250;              // paper §5/§6: 250 PPO epochs; one epoch = one episode [ours]
  int64_t buffer_size = 1024;        // paper §5: rollout buffer of 1024 transitions
  int64_t minibatch_size = 64;       // paper §5: batch size 64
  int64_t update_epochs = 2;         // [ours] actor passes over the buffer per update (~40 s each at 1024)
  bool final_partial_update = true;  // [ours] at the end, learn from a partial buffer >= 1 minibatch
  // ---- exploration (see above)
  double noise_sd = 0.02;  // paper §5 read as normalised units
  double noise_m = 0;      // > 0: paper §5 read as metres; replaces noise_sd [ours]
  // ---- reward and return
  std::string reward = "eq9";            // eq9: the env's reward (paper Eq. 9); graded [ours]: below 10 mm
                                         // 10 - 5 d / 10 mm (keeps paying for accuracy), Eq. 9 beyond
  std::string completion = "bootstrap";  // path complete: bootstrap V like a step limit [ours], or
                                         // terminal (V = 0; the image does not show how far the end is)
  double gamma = 0.99;                   // paper §5
  double gae_lambda = 0.95;              // [ours] GAE (paper: estimator not given)
  double reward_scale = 1.0;             // [ours] the critic and GAE see reward x this (1: the paper)
  // ---- policy loss
  double clip_eps = 0.2;             // paper §5, Eq. 8
  bool normalise_advantages = true;  // [ours] per minibatch, as CleanRL
  double max_grad_norm = 0.5;        // [ours] per network, CleanRL's default
  double target_kl = 0;              // [ours] stop the actor's epochs early beyond this KL (0: never)
  // ---- critic [ours: at the paper's settings it never learns, see README "Reading PPO's diagnostics"]
  bool value_norm = true;              // targets standardised by running return statistics (ValueNorm)
  int64_t critic_epochs = 8;           // critic passes over the buffer per update (cheap: Table III is small)
  int64_t critic_warmup = 2;           // first updates of a fresh critic train it alone, the actor frozen
  bool clip_value_loss = false;        // CleanRL's optional clipped value loss
  std::string critic_input = "image";  // image (paper Table III), or image+state: an asymmetric critic
                                       // that also sees vpf/path_state (the sim's; no policy sees it)
  // ---- learning rates by PPO episode e (paper §5: e < 150: actor 1e-6, critic 2e-6; else 5e-7 / 1e-6)
  int64_t lr_switch_episode = 150;
  double actor_lr = 1e-6, actor_lr_late = 5e-7;
  double critic_lr = 3e-4, critic_lr_late = 1e-4;  // [ours] on standardised targets (paper: 2e-6 / 1e-6)
  double adam_eps = 1e-5;                          // [ours] CleanRL's PPO epsilon; betas PyTorch defaults
  // ---- episodes
  uint64_t seed = 1;               // [ours] noise, fresh critic, env reset seeds
  std::string path = "train";      // paper §5: episodes over the training path
  std::string direction = "both";  // +x, -x, or both: alternate per episode [ours]
  int64_t max_steps = 0;           // per episode, 0: the env's default
  std::string precision = "fp32";  // training passes: fp32 or bf16 CPU autocast (nets/precision.h) [ours]
  std::string realism = "ideal";   // the envs' --realism, recorded in the checkpoint [ours]
};

// +1, -1, or 0 (alternate) for config.direction.
int direction_sign(const PpoConfig& config);

// State inputs of the critic beside the image: 0, or kCriticStateDims for image+state.
int64_t critic_state_dims(const PpoConfig& config);

// PPO learning rates (actor, critic) for 0-based PPO episode `episode`.
std::pair<double, double> ppo_learning_rates(const PpoConfig& config, int64_t episode);

// "# ppo.key = value" lines: comments to the SL config parser, so a PPO checkpoint's
// config text stays readable by load_sl_checkpoint / eval (the actor's frame is kept).
// A key missing from an older checkpoint takes the value that version behaved with.
std::string ppo_config_text(const PpoConfig& config);
PpoConfig ppo_config_from_text(const std::string& text, const std::string& where);

struct PpoRunOptions {
  PpoConfig config;
  std::string init_file, resume_file, out_dir = "out/ppo";
  std::vector<uint32_t> env_ids{0};
  double wait_timeout_s = 30;
  int64_t checkpoint_every = 50;
  int threads = 1;
  bool close_envs = false, publish_status = true, quiet = false;
  bool epochs_given = false;
};

// Names of the options add_ppo_options declares that `vpf train sl` does not know
// (the hybrid command routes them to PPO), and those of them that take no value.
const std::vector<std::string>& ppo_only_option_names();
const std::vector<std::string>& ppo_shared_option_names();  // flags SL has too (`shared` in the table)
const std::vector<std::string>& ppo_switch_names();
void add_ppo_options(CliArgs& args);
PpoRunOptions ppo_options_from(const CliArgs& args);           // throws UsageError for bad values
std::vector<uint32_t> parse_env_ids(const std::string& text);  // "0,1,2"; throws UsageError

}  // namespace vpf::trainer
