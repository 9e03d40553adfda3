#pragma once
// The CSV logs of `vpf train ppo` (Fig. 6b's data), flushed row by row:
//   ppo_episodes.csv, one row per episode (return: the learner's reward, --reward;
//   env_return: the env's Eq. 9):
//     ppo_episode,env_id,env_episode,return,steps,mean_distance_m,end_reason,env_return
//   ppo_log.csv, one row per update (CleanRL's metric names, then the diagnostics of
//   ppo_update.h / ppo_diagnostics.h):
//     update,episodes_done,env_steps,transitions,episodes_in_update,mean_return,avg100_return,
//     approx_kl,clipfrac,explained_variance,policy_loss,value_loss,actor_lr,critic_lr,
//     update_epochs_run,actor_grad_norm,critic_grad_norm,collect_s,update_s,env_steps_per_s,
//     actor_trained,explained_variance_after,critic_loss_before,critic_loss_after,
//     advantage_sd,adv_noise_corr_x,adv_noise_corr_y,off_best_share,actor_step_l2,
//     actor_moved_l2,return_mean,return_sd
// A run resumed after k episodes keeps the rows of the first k episodes (and of the
// updates up to then) and appends, so one file covers the whole run. Torch-free.

#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "trainer/data/rollout_collector.h"

namespace vpf::trainer {

struct UpdateRow {
  int64_t update = 0, episodes_done = 0, transitions = 0, episodes_in_update = 0, update_epochs_run = 0;
  uint64_t env_steps = 0;
  double mean_return = 0, avg100_return = 0, approx_kl = 0, clipfrac = 0, explained_variance = 0;
  double policy_loss = 0, value_loss = 0, actor_lr = 0, critic_lr = 0, actor_grad_norm = 0, critic_grad_norm = 0;
  double collect_s = 0, update_s = 0, env_steps_per_s = 0;
  // Diagnostics (ppo_update.h): actor_moved_l2 is the distance to the starting actor.
  bool actor_trained = true;
  double explained_variance_after = 0, critic_loss_before = 0, critic_loss_after = 0, advantage_sd = 0;
  double adv_noise_corr_x = 0, adv_noise_corr_y = 0, off_best_share = 0, actor_step_l2 = 0, actor_moved_l2 = 0;
  double return_mean = 0, return_sd = 1;  // the critic's running target statistics (ValueNorm)
};

class PpoLogs {
 public:
  // resume_episodes 0: new files. Throws InputError naming a file it cannot open.
  PpoLogs(const std::string& out_dir, int64_t resume_episodes);
  ~PpoLogs();
  PpoLogs(const PpoLogs&) = delete;
  PpoLogs& operator=(const PpoLogs&) = delete;

  void episode(const EpisodeRecord& e);
  void update(const UpdateRow& row);
  const std::vector<double>& returns() const { return returns_; }  // every episode, in order
  int64_t updates_before() const { return updates_before_; }       // rows kept on resume
  double average_of_last(size_t window) const;
  const std::string& episodes_file() const { return episodes_file_; }
  const std::string& updates_file() const { return updates_file_; }

 private:
  std::string episodes_file_, updates_file_;
  std::FILE* episodes_ = nullptr;
  std::FILE* updates_ = nullptr;
  std::vector<double> returns_;
  int64_t updates_before_ = 0;
};

}  // namespace vpf::trainer
