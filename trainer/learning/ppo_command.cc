// `vpf train ppo`, top to bottom as CleanRL's ppo_continuous_action.py: arguments ->
// agent (actor from the SL checkpoint, critic) -> envs over DDS -> loop {rollout into
// the buffer, bootstrap, update, log, checkpoint} -> final checkpoint and Fig. 6b.
#include "trainer/learning/ppo_command.h"

#include <ATen/Parallel.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "pipeline/command_main.h"
#include "pipeline/duration_text.h"
#include "pipeline/errors.h"
#include "pipeline/participant.h"
#include "pipeline/stop.h"
#include "trainer/data/env_conventions.h"
#include "trainer/data/rollout_collector.h"
#include "trainer/data/status_publisher.h"
#include "trainer/learning/ppo_agent.h"
#include "trainer/learning/ppo_logs.h"
#include "trainer/learning/ppo_update.h"
#include "trainer/report/figures.h"
#include "trainer/report/ppo_diagnostics_plot.h"

namespace vpf::trainer {
namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

std::string checkpoint_name(const std::string& dir, int64_t episodes) {
  char name[48];
  std::snprintf(name, sizeof name, "/actor_hybrid_epoch%04lld.ckpt", static_cast<long long>(episodes));
  return dir + name;
}

// The CSV row of one update: the update's statistics and where the run stands.
UpdateRow update_row(const PpoUpdateStats& u, const PpoAgent& agent, int64_t update, const RolloutCollector& collector,
                     int64_t episodes_in_update, double returns_in_update, double avg100, double actor_moved_l2,
                     std::pair<double, double> lrs, double collect_s, uint64_t steps_collected) {
  UpdateRow row;
  row.update = update;
  row.episodes_done = collector.episodes_done();
  row.env_steps = collector.env_steps();
  row.transitions = u.transitions;
  row.episodes_in_update = episodes_in_update;
  row.mean_return = episodes_in_update ? returns_in_update / episodes_in_update : 0;
  row.avg100_return = avg100;
  row.approx_kl = u.approx_kl;
  row.clipfrac = u.clipfrac;
  row.explained_variance = u.explained_variance;
  row.policy_loss = u.policy_loss;
  row.value_loss = u.value_loss;
  row.actor_lr = lrs.first;
  row.critic_lr = lrs.second;
  row.update_epochs_run = u.epochs_run;
  row.actor_grad_norm = u.actor_grad_norm;
  row.critic_grad_norm = u.critic_grad_norm;
  row.collect_s = collect_s;
  row.update_s = u.seconds;
  row.env_steps_per_s = collect_s > 0 ? steps_collected / collect_s : 0;
  row.actor_trained = u.actor_trained;
  row.explained_variance_after = u.explained_variance_after;
  row.critic_loss_before = u.critic_loss_before;
  row.critic_loss_after = u.critic_loss_after;
  row.advantage_sd = u.buffer.advantage_sd;
  row.adv_noise_corr_x = u.buffer.advantage_noise_corr[0];
  row.adv_noise_corr_y = u.buffer.advantage_noise_corr[1];
  row.off_best_share = u.buffer.off_best_share;
  row.actor_step_l2 = u.actor_step_l2;
  row.actor_moved_l2 = actor_moved_l2;
  row.return_mean = agent.value_norm ? agent.value_stats.mean() : 0;
  row.return_sd = agent.value_norm ? agent.value_stats.sd() : 1;
  return row;
}

void print_update(const UpdateRow& row, int64_t epochs, double eta_s) {
  std::fprintf(stderr,
               "vpf train ppo: update %lld%s: episodes %lld/%lld, %lld transitions, return mean %.1f avg100 %.1f | "
               "critic: explained variance %.3f -> %.3f, loss %.3g -> %.3g | gradient: off-best %.1f %%, "
               "advantage sd %.3g, corr(A, z) %+.3f %+.3f | actor: moved %.3g (total %.3g), approx_kl %.2e "
               "clipfrac %.3f | lr %.0e/%.0e, collect %.1f s (%.1f steps/s) update %.1f s, ETA %s\n",
               static_cast<long long>(row.update), row.actor_trained ? "" : " (critic warm-up, actor frozen)",
               static_cast<long long>(row.episodes_done), static_cast<long long>(epochs),
               static_cast<long long>(row.transitions), row.mean_return, row.avg100_return, row.explained_variance,
               row.explained_variance_after, row.critic_loss_before, row.critic_loss_after, 100 * row.off_best_share,
               row.advantage_sd, row.adv_noise_corr_x, row.adv_noise_corr_y, row.actor_step_l2, row.actor_moved_l2,
               row.approx_kl, row.clipfrac, row.actor_lr, row.critic_lr, row.collect_s, row.env_steps_per_s,
               row.update_s, duration_text(eta_s).c_str());
}

}  // namespace

int run_ppo_command(int argc, const char* const* argv) {
  // ---- Arguments
  CliArgs args("vpf train ppo",
               "PPO (paper §5) from a supervised actor, driving `vpf sim --mode env` processes over DDS.\n"
               "  vpf sim --mode env --env-id 0 &  vpf sim --mode env --env-id 1 &\n"
               "  vpf train ppo --init out/sl/actor_sl_epoch0250.ckpt --env-ids 0,1 --out out/ppo\n"
               "Writes DIR/ppo_log.csv (per update, with the diagnostics), DIR/ppo_episodes.csv (per episode),\n"
               "DIR/ppo_rewards.png (Fig. 6b), DIR/ppo_diagnostics.png, DIR/actor_hybrid_epochNNNN.ckpt and\n"
               "DIR/actor_hybrid_final.ckpt.\n"
               "Exploration: u = actor mean + N(0, sd) in the normalised (tanh) action space, sd = --noise-sd, or\n"
               "--noise-m metres through the actor's Eq. 1-2 scaling; log_prob is that of the unclipped u, the env\n"
               "gets scaling^-1(clamp(u, -1, 1)) metres in the actor's frame.");
  add_dds_options(args);
  add_ppo_options(args);
  if (!args.parse(argc, argv)) return kExitOk;
  const PpoRunOptions o = ppo_options_from(args);
  at::set_num_threads(o.threads);  // libtorch defaults to 1 thread here (measured here)
  install_stop_signals();
  std::error_code error;
  std::filesystem::create_directories(o.out_dir, error);
  if (error) throw InputError("--out: cannot create folder '" + o.out_dir + "': " + error.message());

  // ---- Agent: actor (+ scaling, frame) from the checkpoint; critic fresh unless held
  const bool resume = !o.resume_file.empty();
  const std::string start_file = resume ? o.resume_file : o.init_file;
  PpoAgent agent(start_file, resume, o.config);
  PpoConfig c = resume ? agent.resumed_config : o.config;
  if (resume && o.epochs_given) c.epochs = o.config.epochs;
  const int64_t first_episode = agent.episodes_done;
  std::string config_line = ppo_config_text(c);
  for (char& ch : config_line) ch = ch == '\n' ? ';' : ch;
  const PpoAgent::Sd noise_sd = agent.exploration_sd(c);
  std::fprintf(stderr,
               "vpf train ppo: %s %s: %s-frame actor, %s critic (sees %s), episodes %lld..%lld, %d thread(s)\n  %s\n"
               "  exploration sd %.4g / %.4g normalised = %.2f / %.2f mm per step\n  config: %s\n",
               resume ? "resuming" : "starting from", start_file.c_str(), agent.sl_config.action_frame.c_str(),
               agent.critic_loaded ? "its" : "a fresh", c.critic_input.c_str(), static_cast<long long>(first_episode),
               static_cast<long long>(c.epochs - 1), o.threads, agent.scaling.describe().c_str(), noise_sd[0],
               noise_sd[1], noise_sd[0] * agent.scaling.metres_per_unit(0) * 1e3,
               noise_sd[1] * agent.scaling.metres_per_unit(1) * 1e3, config_line.c_str());

  // ---- Environments over DDS
  Participant participant(dds_options_from(args, "vpf train"));
  std::unique_ptr<StatusPublisher> status;
  if (o.publish_status) status = std::make_unique<StatusPublisher>(participant);
  const bool critic_sees_state = critic_state_dims(c) > 0;
  EnvDriver driver(participant, o.env_ids, critic_sees_state);
  driver.wait_matched(std::chrono::milliseconds(static_cast<int64_t>(std::min(o.wait_timeout_s, 5.0) * 1000)));
  // A policy must not learn from images of other conventions than it was trained on.
  for (size_t i = 0; i < o.env_ids.size(); ++i) {
    const std::string note =
        check_env_conventions(driver, i, agent.sl_config.conventions, start_file, std::chrono::seconds(3));
    if (!note.empty()) std::fprintf(stderr, "vpf train ppo: note: %s\n", note.c_str());
  }
  CollectorOptions co;
  co.reset.policy_conventions = agent.sl_config.conventions;
  co.reset.path = c.path;
  co.reset.max_steps = static_cast<uint32_t>(c.max_steps);
  co.reset.seed = c.seed * 1000003ull;
  co.direction = direction_sign(c);
  co.reward = reward_kind_from(c.reward);
  co.completion_terminal = c.completion == "terminal";
  co.episode_budget = c.epochs;
  co.episodes_done = first_episode;
  co.frame = agent.sl_config.action_frame == "camera" ? msg::FRAME_CAMERA : msg::FRAME_WORKBENCH;
  co.wait_timeout_s = o.wait_timeout_s;
  co.path_state = critic_sees_state;
  co.on_notice = [](const std::string& text) { std::fprintf(stderr, "vpf train ppo: %s\n", text.c_str()); };
  RolloutCollector collector(driver, co);

  // ---- Storage, logs, randomness (from seed and the episode reached: resumable)
  RolloutBuffer buffer(c.buffer_size, static_cast<int64_t>(o.env_ids.size()));
  PpoLogs logs(o.out_dir, first_episode);
  std::mt19937_64 rng(c.seed * 0x9E3779B97F4A7C15ull + static_cast<uint64_t>(first_episode) + 1);
  const PolicyFn policy = [&](const uint8_t* pixels, const DirectionCue* cues, const CriticState* states, int64_t n) {
    const ActBatch a = agent.act(pixels, cues, states, n, noise_sd, rng);
    std::vector<PolicyStep> steps(n);
    for (int64_t i = 0; i < n; ++i) steps[i] = {a.action[i], a.mean[i], a.action_m[i], a.log_prob[i], a.value[i]};
    return steps;
  };
  const ValueFn value = [&](const uint8_t* pixels, const CriticState* states, int64_t n) {
    return agent.values(pixels, states, n);
  };
  int64_t update = logs.updates_before(), episodes_in_update = 0, last_checkpoint_episodes = first_episode;
  double returns_in_update = 0;
  const auto on_episode = [&](const EpisodeRecord& e) {
    logs.episode(e);
    ++episodes_in_update;
    returns_in_update += e.total_return;
    if (!o.quiet)
      std::fprintf(stderr, "vpf train ppo: episode %lld (env %u): return %.0f, %u steps, mean distance %.1f mm, %s\n",
                   static_cast<long long>(e.ppo_episode + 1), e.env_id, e.total_return, e.steps,
                   e.mean_distance_m * 1e3, e.end_reason.c_str());
  };
  const auto should_stop = [] { return stop_requested(); };
  std::string last_checkpoint;
  const auto save = [&](const std::string& file) {
    agent.save(file, collector.episodes_done(), c);
    last_checkpoint = file;
    if (!o.quiet) std::fprintf(stderr, "vpf train ppo: checkpoint %s\n", file.c_str());
  };
  const auto run_start = Clock::now();
  const std::vector<torch::Tensor> initial_actor = agent.actor_snapshot();
  const std::string diagnostics_png = o.out_dir + "/ppo_diagnostics.png";
  if (!o.quiet)
    std::fprintf(stderr, "vpf train ppo: domain %u, driving env id(s) %s on path '%s'\n", driver.domain_id(),
                 args.get("env-ids").c_str(), c.path.c_str());

  // ---- Training loop
  while (!collector.budget_spent() && !stop_requested()) {
    // Rollout: act in every env until the buffer holds buffer_size transitions.
    const auto collect_start = Clock::now();
    const uint64_t steps_before = collector.env_steps();
    collector.fill(buffer, policy, value, on_episode, should_stop);
    const double collect_s = since(collect_start);
    if (stop_requested()) break;
    const bool full = buffer.full();
    if (!full && !(c.final_partial_update && buffer.size() >= c.minibatch_size)) break;  // leftovers at the end

    // Update: learning rates by PPO episode (paper §5), then the critic and (after a fresh
    // critic's warm-up) the actor.
    const auto lrs = ppo_learning_rates(c, collector.episodes_done());
    agent.set_learning_rates(lrs.first, lrs.second);
    const bool warm_up = !agent.critic_loaded && update < c.critic_warmup;
    const PpoUpdateStats u = ppo_update(agent, buffer, c, rng, !warm_up);
    buffer.clear();

    // Logs: CSV row, vpf/trainer_status, progress line with ETA.
    const UpdateRow row =
        update_row(u, agent, update++, collector, episodes_in_update, returns_in_update, logs.average_of_last(100),
                   agent.actor_distance_to(initial_actor), lrs, collect_s, collector.env_steps() - steps_before);
    logs.update(row);
    report::plot_ppo_diagnostics(logs.updates_file(), diagnostics_png);
    const int64_t done_now = collector.episodes_done() - first_episode;
    const double eta_s = done_now > 0 ? since(run_start) / done_now * (c.epochs - collector.episodes_done()) : 0;
    if (status)
      status->publish({"ppo", static_cast<uint32_t>(collector.episodes_done()), static_cast<uint32_t>(c.epochs),
                       u.policy_loss, u.value_loss, row.avg100_return, lrs.first, lrs.second, eta_s});
    if (!o.quiet) print_update(row, c.epochs, eta_s);
    episodes_in_update = 0;
    returns_in_update = 0;
    // Checkpoint when --checkpoint-every episodes passed since the last one.
    if (o.checkpoint_every > 0 &&
        collector.episodes_done() / o.checkpoint_every > last_checkpoint_episodes / o.checkpoint_every &&
        !collector.budget_spent()) {
      save(checkpoint_name(o.out_dir, collector.episodes_done()));
      last_checkpoint_episodes = collector.episodes_done();
    }
    if (!full) break;
  }

  // ---- End (also on Ctrl-C): checkpoints, Fig. 6b, optionally close the envs
  if (collector.episodes_done() > first_episode || !stop_requested()) {
    save(checkpoint_name(o.out_dir, collector.episodes_done()));
    agent.save(o.out_dir + "/actor_hybrid_final.ckpt", collector.episodes_done(), c);
  }
  const std::string png = o.out_dir + "/ppo_rewards.png";
  if (!logs.returns().empty()) report::plot_rewards(logs.returns(), png, 100);
  const bool has_diagnostics = std::filesystem::exists(diagnostics_png);
  if (o.close_envs) driver.close_all();
  const double moved = std::sqrt(agent.actor_distance_to(start_file));
  std::printf(
      "vpf train ppo summary: %lld episodes (%lld..%lld), %llu env steps, %lld updates in %s, avg100 return %.1f, "
      "actor weights moved %.6g (L2) from %s, log %s, episodes %s, plot %s, diagnostics %s, checkpoint %s\n",
      static_cast<long long>(collector.episodes_done() - first_episode), static_cast<long long>(first_episode),
      static_cast<long long>(collector.episodes_done() - 1), static_cast<unsigned long long>(collector.env_steps()),
      static_cast<long long>(update - logs.updates_before()), duration_text(since(run_start)).c_str(),
      logs.average_of_last(100), moved, start_file.c_str(), logs.updates_file().c_str(), logs.episodes_file().c_str(),
      logs.returns().empty() ? "(none)" : png.c_str(), has_diagnostics ? diagnostics_png.c_str() : "(none)",
      last_checkpoint.empty() ? "(none)" : last_checkpoint.c_str());
  if (collector.envs_lost() > 0)
    std::printf("vpf train ppo: %llu env loss(es) during the run, %llu unfinished step(s) dropped\n",
                static_cast<unsigned long long>(collector.envs_lost()),
                static_cast<unsigned long long>(collector.dropped_steps()));
  return stop_requested() ? kExitError : kExitOk;
}

}  // namespace vpf::trainer
