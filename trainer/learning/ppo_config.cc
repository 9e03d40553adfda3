#include "trainer/learning/ppo_config.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <thread>

#include "pipeline/config_fields.h"
#include "pipeline/errors.h"
#include "trainer/learning/ppo_rollout.h"
#include "trainer/learning/realism_option.h"
#include "trainer/nets/precision.h"

namespace vpf::trainer {
namespace {

std::string number(double v) { return field_number_text(v); }

// One hyper-parameter per row: flag, checkpoint key, help, member, valid values
// (pipeline/config_fields.h). `shared` marks the options SL has too (hybrid routing).
using Field = ConfigField<PpoConfig>;

const std::vector<Field>& fields() {
  static const std::vector<Field> table = {
      {"epochs", "epochs", "N", "PPO episodes in total (paper §5/§6: 250; an epoch = one episode [ours])",
       &PpoConfig::epochs, 1, 1e9, nullptr, true, nullptr, true},
      {"buffer-size", "buffer_size", "N", "transitions per update (paper §5: 1024)", &PpoConfig::buffer_size, 2, 1e7},
      {"minibatch-size", "minibatch_size", "N", "minibatch size (paper §5: 64)", &PpoConfig::minibatch_size, 1, 1e7},
      {"update-epochs", "update_epochs", "K", "actor passes over the buffer per update [ours: ~40 s each at 1024]",
       &PpoConfig::update_epochs, 1, 1000},
      {"no-final-update", "final_partial_update", "", "at the end, drop a partial buffer instead of learning from it",
       &PpoConfig::final_partial_update, 0, 0, nullptr, false},
      {"noise-sd", "noise_sd", "SD", "exploration N(0, SD) in the normalised action space (paper §5: 0.02)",
       &PpoConfig::noise_sd, 1e-6, 10},
      {"noise-m", "noise_m", "M",
       "exploration SD in metres per action component, instead of --noise-sd (paper §5's 0.02 read as 20 mm) [ours; "
       "0: off]",
       &PpoConfig::noise_m, 0, 1, nullptr, true, "0"},
      {"reward", "reward", "eq9|graded",
       "eq9: the env's Eq. 9 reward; graded [ours]: 10 - 5 d/10 mm below 10 mm, Eq. 9 beyond", &PpoConfig::reward, 0, 0,
       "eq9|graded", true, "eq9"},
      {"completion", "completion", "bootstrap|terminal",
       "a completed path: bootstrap V like a step limit [ours], or terminal (V = 0, the paper's reading)",
       &PpoConfig::completion, 0, 0, "bootstrap|terminal", true, "terminal"},
      {"gamma", "gamma", "G", "discount (paper §5: 0.99)", &PpoConfig::gamma, 0, 1},
      {"gae-lambda", "gae_lambda", "L", "GAE lambda [ours; paper: estimator not given]", &PpoConfig::gae_lambda, 0, 1},
      {"reward-scale", "reward_scale", "S", "the critic and GAE see reward x S [ours; 1: the paper]",
       &PpoConfig::reward_scale, 1e-9, 1e9},
      {"clip-eps", "clip_eps", "E", "surrogate clip (paper §5, Eq. 8: 0.2)", &PpoConfig::clip_eps, 1e-6, 10},
      {"no-adv-norm", "normalise_advantages", "", "do not normalise advantages per minibatch [ours: normalised]",
       &PpoConfig::normalise_advantages, 0, 0, nullptr, false},
      {"max-grad-norm", "max_grad_norm", "N", "gradient-norm clip per network [ours, CleanRL: 0.5; 0: none]",
       &PpoConfig::max_grad_norm, 0, 1e9},
      {"target-kl", "target_kl", "KL", "end the actor's epochs early once approx-KL exceeds this [ours; 0: never]",
       &PpoConfig::target_kl, 0, 1e9},
      {"no-value-norm", "value_norm", "",
       "the critic learns raw returns (the paper) instead of returns standardised by running statistics [ours]",
       &PpoConfig::value_norm, 0, 0, nullptr, false, "0"},
      {"critic-epochs", "critic_epochs", "K", "critic passes over the buffer per update [ours: 8]",
       &PpoConfig::critic_epochs, 1, 1000, nullptr, true, nullptr},
      {"critic-warmup", "critic_warmup", "N", "updates that train a fresh critic alone, the actor frozen [ours: 2]",
       &PpoConfig::critic_warmup, 0, 1e6, nullptr, true, "0"},
      {"clip-value-loss", "clip_value_loss", "", "clip the value loss like the policy ratio [ours, CleanRL option]",
       &PpoConfig::clip_value_loss, 0, 0, nullptr, true},
      {"critic-input", "critic_input", "image|image+state",
       "what the critic sees: the image (paper Table III), or also the envs' vpf/path_state (lateral offset, heading "
       "error, arc length to go, progress; an asymmetric critic, no policy sees it) [ours]",
       &PpoConfig::critic_input, 0, 0, "image|image+state", true, "image"},
      {"lr-switch-episode", "lr_switch_episode", "E", "episode where the learning rates drop (paper §5: 150)",
       &PpoConfig::lr_switch_episode, 0, 1e9},
      {"actor-lr", "actor_lr", "LR", "actor Adam rate before the switch (paper §5: 1e-6)", &PpoConfig::actor_lr, 0, 1},
      {"actor-lr-late", "actor_lr_late", "LR", "actor Adam rate from the switch (paper §5: 5e-7)",
       &PpoConfig::actor_lr_late, 0, 1},
      {"critic-lr", "critic_lr", "LR", "critic Adam rate before the switch [ours: 3e-4; paper §5: 2e-6]",
       &PpoConfig::critic_lr, 0, 1},
      {"critic-lr-late", "critic_lr_late", "LR", "critic Adam rate from the switch [ours: 1e-4; paper §5: 1e-6]",
       &PpoConfig::critic_lr_late, 0, 1},
      {"adam-eps", "adam_eps", "E", "Adam epsilon [ours, CleanRL PPO: 1e-5]", &PpoConfig::adam_eps, 1e-12, 1},
      {"seed", "seed", "N", "seed of the noise, a fresh critic and the env resets [ours]", &PpoConfig::seed, 0, 1.8e19,
       nullptr, true, nullptr, true},
      {"path", "path", "train|test|NAME|generated|FILE.csv",
       "path of every episode (paper §5: the training path; generated: a new random path per episode [ours])",
       &PpoConfig::path},
      {"direction", "direction", "+x|-x|both", "travel direction; both alternates per episode [ours]",
       &PpoConfig::direction, 0, 0, "+x|-x|both"},
      {"max-steps", "max_steps", "N", "step limit per episode (0: the env's default) [ours]", &PpoConfig::max_steps, 0,
       4e9},
      {"precision", "precision", "auto|fp32|bf16",
       "actor and critic updates in fp32, or bf16 by CPU autocast (weights stay fp32; rollouts fp32); auto: bf16 "
       "where the CPU has native bfloat16 [ours]",
       &PpoConfig::precision, 0, 0, "auto|fp32|bf16", true, "fp32", true,
       "auto"},  // resolved in ppo_options_from; a config built in code stays fp32
      {"realism", "realism", "NAME[:KEY=V,..]",
       "the --realism of the envs, recorded in the checkpoint ('help' lists the profiles)", &PpoConfig::realism, 0, 0,
       nullptr, true, "ideal", true},
  };
  return table;
}

std::string legacy_direction(const std::string& v) {  // checkpoints before "+x|-x|both" stored +1/-1/0
  return v == "1" ? "+x" : v == "-1" ? "-x" : v == "0" ? "both" : v;
}

}  // namespace

int direction_sign(const PpoConfig& c) { return c.direction == "+x" ? 1 : c.direction == "-x" ? -1 : 0; }

int64_t critic_state_dims(const PpoConfig& c) { return c.critic_input == "image+state" ? kCriticStateDims : 0; }

std::pair<double, double> ppo_learning_rates(const PpoConfig& c, int64_t episode) {
  if (episode < c.lr_switch_episode) return {c.actor_lr, c.critic_lr};
  return {c.actor_lr_late, c.critic_lr_late};
}

std::string ppo_config_text(const PpoConfig& c) { return fields_text(fields(), c, "# ppo."); }

PpoConfig ppo_config_from_text(const std::string& text, const std::string& where) {
  PpoConfig c;
  const std::vector<std::string> read =
      read_fields_text(fields(), text, where, "# ppo.", c, [](const std::string& key, const std::string& value) {
        return key == "direction" ? legacy_direction(value) : value;
      });
  if (read.empty()) throw InputError(where + ": holds no PPO config (not a checkpoint of `vpf train ppo`)");
  // Older checkpoints: the critic made as many passes as the actor.
  if (std::find(read.begin(), read.end(), "critic_epochs") == read.end()) c.critic_epochs = c.update_epochs;
  return c;
}

std::vector<uint32_t> parse_env_ids(const std::string& text) {
  std::vector<uint32_t> ids;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');) {
    char* end = nullptr;
    const unsigned long long id = std::strtoull(item.c_str(), &end, 10);
    if (item.empty() || *end != '\0' || id >= 4294967295ull)
      throw UsageError("option '--env-ids' expects comma-separated env ids like 0,1,2; got '" + text + "'");
    for (uint32_t seen : ids)
      if (seen == id) throw UsageError("option '--env-ids' names env " + item + " twice");
    ids.push_back(static_cast<uint32_t>(id));
  }
  if (ids.empty()) throw UsageError("option '--env-ids' names no env");
  return ids;
}

const std::vector<std::string>& ppo_only_option_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n = {"init", "env-ids", "checkpoint-every", "close-envs"};
    for (const Field& f : fields())
      if (!f.shared) n.push_back(f.flag);
    return n;
  }();
  return names;
}

const std::vector<std::string>& ppo_shared_option_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const Field& f : fields())
      if (f.shared) n.push_back(f.flag);
    return n;
  }();
  return names;
}

const std::vector<std::string>& ppo_switch_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n = {"close-envs"};
    for (const Field& f : fields())
      if (is_switch_field(f)) n.push_back(f.flag);
    return n;
  }();
  return names;
}

void add_ppo_options(CliArgs& a) {
  const PpoConfig d;
  a.add_option("init", "CHECKPOINT",
               "start from this actor (an SL checkpoint: weights, Eq. 1-2 scaling, action frame)");
  a.add_option("resume", "CHECKPOINT", "continue a PPO run from one of its checkpoints (actor, critic, Adam, episode)");
  a.add_option("out", "DIR", "folder for checkpoints, CSV logs and the plots", "out/ppo");
  a.add_option("env-ids", "K,K,..", "ids of the running `vpf sim --mode env` processes to drive", "0");
  add_field_options(a, fields(), d);
  a.add_option("checkpoint-every", "N", "checkpoint every N PPO episodes (0: only at the end)", "50");
  a.add_option("wait-timeout", "S", "error when an env does not answer within S seconds", "30");
  a.add_switch("close-envs", "send COMMAND_CLOSE to the envs at the end (default: leave them running)");
  a.add_option("threads", "N", "CPU threads for libtorch (the default is this machine's core count)",
               std::to_string(std::max(1u, std::thread::hardware_concurrency())));
  a.add_switch("no-status", "do not publish vpf/trainer_status");
  a.add_switch("quiet", "no progress lines");
}

PpoRunOptions ppo_options_from(const CliArgs& a) {
  PpoRunOptions o;
  PpoConfig& c = o.config;
  read_field_options(a, fields(), c);
  c.realism = checked_realism(c.realism);
  c.precision = precision_name(parse_precision(c.precision, "precision"));  // auto -> what this CPU does best
  if (c.minibatch_size > c.buffer_size)
    throw UsageError("option '--minibatch-size' (" + a.get("minibatch-size") + ") exceeds '--buffer-size' (" +
                     a.get("buffer-size") + ")");
  o.init_file = a.get("init");
  o.resume_file = a.get("resume");
  if (o.init_file.empty() == o.resume_file.empty())
    throw UsageError("give exactly one of '--init CHECKPOINT' (start) or '--resume CHECKPOINT' (continue)");
  o.out_dir = a.get("out");
  o.env_ids = parse_env_ids(a.get("env-ids"));
  o.epochs_given = a.has("epochs");
  const auto positive = [&](const char* name, double lo, double hi) {
    const double v = a.get_double(name);
    if (!(v >= lo && v <= hi))
      throw UsageError(std::string("option '--") + name + "' must be in [" + number(lo) + ", " + number(hi) +
                       "], got '" + a.get(name) + "'");
    return v;
  };
  o.checkpoint_every = a.get_int("checkpoint-every");
  if (o.checkpoint_every < 0)
    throw UsageError("option '--checkpoint-every' must be >= 0, got '" + a.get("checkpoint-every") + "'");
  o.wait_timeout_s = positive("wait-timeout", 0.05, 86400);
  o.threads = static_cast<int>(a.get_int("threads"));
  if (o.threads < 1 || o.threads > 256)
    throw UsageError("option '--threads' must be in [1, 256], got '" + a.get("threads") + "'");
  o.close_envs = a.get_switch("close-envs");
  o.publish_status = !a.get_switch("no-status");
  o.quiet = a.get_switch("quiet");
  return o;
}

}  // namespace vpf::trainer
