#include "trainer/learning/ppo_agent.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include <torch/torch.h>

#include "pipeline/errors.h"
#include "trainer/learning/checkpoint.h"
#include "trainer/learning/ppo_loss.h"
#include "trainer/nets/image_input.h"

namespace vpf::trainer {
namespace {

std::string without_ppo_lines(const std::string& text) {
  std::istringstream in(text);
  std::string out;
  for (std::string line; std::getline(in, line);)
    if (line.rfind("# ppo.", 0) != 0 && line.rfind("# ppo_state.", 0) != 0) out += line + "\n";
  return out;
}

// An input beside the image, [n, dims] copied from `values`; undefined when the network takes
// none (dims 0). A network that takes one but gets none is the caller's bug.
torch::Tensor side_input(const float* values, int64_t n, int64_t dims, const char* what) {
  if (dims == 0) return {};
  if (!values) throw std::invalid_argument(std::string("PpoAgent: the network takes ") + what + ", but none was given");
  return torch::from_blob(const_cast<float*>(values), {n, dims}, torch::kFloat32).clone();
}

std::unique_ptr<torch::optim::Adam> make_adam(torch::nn::Module& net, double lr, double eps) {
  torch::optim::AdamOptions options(lr);
  options.eps(eps);  // betas: PyTorch's defaults [ours]
  return std::make_unique<torch::optim::Adam>(net.parameters(), options);
}

}  // namespace

PpoAgent::PpoAgent(const std::string& file, bool resume, const PpoConfig& config) {
  const CheckpointInfo info = read_checkpoint_info(file);  // InputError naming the file
  sl_config = sl_config_from_text(info.config_text, file + " (config)");
  sl_config_text = without_ppo_lines(info.config_text);
  scaling = info.scaling;
  if (resume) {
    resumed_config = ppo_config_from_text(info.config_text, file + " (config)");
    if (!info.has_critic) throw InputError("checkpoint '" + file + "': holds no critic, so it is not a PPO checkpoint");
  }
  const PpoConfig& c = resume ? resumed_config : config;
  torch::manual_seed(c.seed);        // a fresh critic's weights follow from the seed
  if (info.has_critic && !resume) {  // a PPO checkpoint as the start of a new run
    const PpoConfig held = ppo_config_from_text(info.config_text, file + " (config)");
    if (held.critic_input != c.critic_input)
      throw InputError("checkpoint '" + file + "': its critic sees '" + held.critic_input + "', not '" +
                       c.critic_input +
                       "' (--critic-input): start from an SL checkpoint for a fresh critic, or use --critic-input " +
                       held.critic_input);
  }
  actor = Actor(actor_cue_dims(sl_config));
  critic = Critic(critic_state_dims(c));
  set_channels_last(*actor, sl_config.channels_last);
  set_channels_last(*critic, sl_config.channels_last);
  const auto [actor_lr, critic_lr] = ppo_learning_rates(c, resume ? info.epoch : 0);  // SL epochs are not PPO episodes
  actor_optimizer = make_adam(*actor, actor_lr, c.adam_eps);
  critic_optimizer = make_adam(*critic, critic_lr, c.adam_eps);
  // Starting from SL: fresh Adam moments (the SL ones belong to another objective).
  load_checkpoint(file, actor, resume ? actor_optimizer.get() : nullptr, info.has_critic ? &critic : nullptr,
                  resume ? critic_optimizer.get() : nullptr);
  critic_loaded = info.has_critic;
  episodes_done = resume ? info.epoch : 0;
  value_norm = c.value_norm;
  // A critic from a checkpoint comes with the statistics it learnt under (none: identity).
  if (info.has_critic) value_stats.from_text(info.config_text, file + " (config)");
}

PpoAgent::Sd PpoAgent::exploration_sd(const PpoConfig& c) const {
  if (c.noise_m <= 0) return {c.noise_sd, c.noise_sd};
  return {c.noise_m / scaling.metres_per_unit(0), c.noise_m / scaling.metres_per_unit(1)};
}

torch::Tensor PpoAgent::state_input(const float* states, int64_t n) const {
  return side_input(states, n, critic->state_dims(), "the path state (critic)");
}

torch::Tensor PpoAgent::cue_input(const float* cues, int64_t n) const {
  return side_input(cues, n, actor->cue_dims(), "a direction cue (actor)");
}

torch::Tensor PpoAgent::value_of(const torch::Tensor& x, const torch::Tensor& state) {
  const torch::Tensor v = critic->forward(x, state).reshape({x.size(0)});
  if (!value_norm) return v;
  return v * value_stats.sd() + value_stats.mean();
}

std::vector<torch::Tensor> PpoAgent::actor_snapshot() const {
  torch::NoGradGuard no_grad;
  std::vector<torch::Tensor> copy;
  for (const torch::Tensor& p : actor->parameters()) copy.push_back(p.detach().clone());
  return copy;
}

double PpoAgent::actor_distance_to(const std::vector<torch::Tensor>& snapshot) const {
  torch::NoGradGuard no_grad;
  double sum = 0;
  const auto mine = actor->parameters();
  for (size_t i = 0; i < mine.size(); ++i) sum += (mine[i] - snapshot[i]).pow(2).sum().item<double>();
  return std::sqrt(sum);
}

torch::Tensor PpoAgent::input(const uint8_t* pixels, int64_t n) const {
  const torch::Tensor raw =
      torch::from_blob(const_cast<uint8_t*>(pixels), {n, kImageSidePx, kImageSidePx, kImageChannels}, torch::kUInt8);
  return images_to_input(raw, sl_config.channels_last);
}

ActBatch PpoAgent::act(const uint8_t* pixels, const DirectionCue* cues, const CriticState* states, int64_t n,
                       const Sd& noise_sd, std::mt19937_64& rng) {
  torch::NoGradGuard no_grad;
  const torch::Tensor x = input(pixels, n);
  const torch::Tensor cue = cue_input(cues ? cues->data() : nullptr, n);
  const torch::Tensor mean = actor->forward(x, cue).to(torch::kFloat32).contiguous();
  const torch::Tensor value =
      value_of(x, state_input(states ? states->data() : nullptr, n)).to(torch::kFloat32).contiguous();
  // Exploration (paper §5): u = pi(s) + N(0, sd_d), normalised space; seeded host RNG.
  std::normal_distribution<float> noise(0.0f, 1.0f);
  torch::Tensor u = mean.clone();
  float* up = u.data_ptr<float>();
  for (int64_t i = 0; i < n * 2; ++i) up[i] += static_cast<float>(noise_sd[i % 2]) * noise(rng);
  const torch::Tensor log_prob = gaussian_log_prob(u, mean, noise_sd).to(torch::kFloat32).contiguous();
  ActBatch out;
  const float* mp = mean.data_ptr<float>();
  for (int64_t i = 0; i < n; ++i) {
    out.mean.push_back({mp[2 * i], mp[2 * i + 1]});
    out.action.push_back({up[2 * i], up[2 * i + 1]});
    // The env gets the clipped action in metres; the log-prob stays that of u.
    const OutputScaling::Vec clipped = {std::clamp<double>(up[2 * i], -1, 1), std::clamp<double>(up[2 * i + 1], -1, 1)};
    out.action_m.push_back(scaling.inverse(clipped));
    out.log_prob.push_back(log_prob.data_ptr<float>()[i]);
    out.value.push_back(value.data_ptr<float>()[i]);
  }
  return out;
}

std::vector<float> PpoAgent::values(const uint8_t* pixels, const CriticState* states, int64_t n) {
  torch::NoGradGuard no_grad;
  const torch::Tensor v =
      value_of(input(pixels, n), state_input(states ? states->data() : nullptr, n)).to(torch::kFloat32).contiguous();
  return std::vector<float>(v.data_ptr<float>(), v.data_ptr<float>() + n);
}

void PpoAgent::set_learning_rates(double actor_lr, double critic_lr) {
  for (auto& g : actor_optimizer->param_groups()) static_cast<torch::optim::AdamOptions&>(g.options()).lr(actor_lr);
  for (auto& g : critic_optimizer->param_groups()) static_cast<torch::optim::AdamOptions&>(g.options()).lr(critic_lr);
}

void PpoAgent::save(const std::string& file, int64_t episodes, const PpoConfig& config) {
  CheckpointInfo info;
  info.epoch = episodes;
  info.seed = config.seed;
  info.config_text = sl_config_text + ppo_config_text(config) + value_stats.to_text();
  info.scaling = scaling;
  save_checkpoint(file, info, actor, *actor_optimizer, &critic, critic_optimizer.get());
}

double PpoAgent::actor_distance_to(const std::string& file) {
  Actor other(actor->cue_dims());
  load_checkpoint(file, other, nullptr);
  torch::NoGradGuard no_grad;
  double sum = 0;
  const auto mine = actor->parameters(), theirs = other->parameters();
  for (size_t i = 0; i < mine.size(); ++i) sum += (mine[i] - theirs[i]).pow(2).sum().item<double>();
  return sum;
}

}  // namespace vpf::trainer
