#include "trainer/learning/ppo_logs.h"

#include <fstream>
#include <sstream>

#include "pipeline/errors.h"

namespace vpf::trainer {
namespace {

constexpr const char* kEpisodesHeader =
    "ppo_episode,env_id,env_episode,return,steps,mean_distance_m,end_reason,env_return";
constexpr const char* kUpdatesHeader =
    "update,episodes_done,env_steps,transitions,episodes_in_update,mean_return,avg100_return,approx_kl,clipfrac,"
    "explained_variance,policy_loss,value_loss,actor_lr,critic_lr,update_epochs_run,actor_grad_norm,"
    "critic_grad_norm,collect_s,update_s,env_steps_per_s,actor_trained,explained_variance_after,critic_loss_before,"
    "critic_loss_after,advantage_sd,adv_noise_corr_x,adv_noise_corr_y,off_best_share,actor_step_l2,actor_moved_l2,"
    "return_mean,return_sd";

// Rows of `file` (after its header) whose column `column` is < limit (keep_equal: <=).
std::vector<std::string> kept_rows(const std::string& file, int column, int64_t limit, bool keep_equal) {
  std::vector<std::string> rows;
  std::ifstream in(file);
  std::string line;
  if (!std::getline(in, line)) return rows;
  while (std::getline(in, line)) {
    std::stringstream fields(line);
    std::string field;
    for (int c = 0; c <= column && std::getline(fields, field, ','); ++c) {
    }
    try {
      const int64_t v = std::stoll(field);
      if (v < limit || (keep_equal && v == limit)) rows.push_back(line);
    } catch (const std::exception&) {
      throw InputError(file + ": unreadable row '" + line + "' (cannot resume this log)");
    }
  }
  return rows;
}

std::FILE* open_with(const std::string& file, const char* header, const std::vector<std::string>& rows) {
  std::FILE* f = std::fopen(file.c_str(), "w");
  if (!f) throw InputError(file + ": cannot open for writing");
  std::fprintf(f, "%s\n", header);
  for (const std::string& row : rows) std::fprintf(f, "%s\n", row.c_str());
  std::fflush(f);
  return f;
}

}  // namespace

PpoLogs::PpoLogs(const std::string& dir, int64_t resume_episodes)
    : episodes_file_(dir + "/ppo_episodes.csv"), updates_file_(dir + "/ppo_log.csv") {
  std::vector<std::string> episode_rows, update_rows;
  if (resume_episodes > 0) {
    episode_rows = kept_rows(episodes_file_, 0, resume_episodes, false);
    update_rows = kept_rows(updates_file_, 1, resume_episodes, true);
    for (const std::string& row : episode_rows) {
      std::stringstream fields(row);
      std::string field;
      for (int c = 0; c <= 3 && std::getline(fields, field, ','); ++c) {
      }
      returns_.push_back(std::stod(field));
    }
    updates_before_ = static_cast<int64_t>(update_rows.size());
  }
  episodes_ = open_with(episodes_file_, kEpisodesHeader, episode_rows);
  updates_ = open_with(updates_file_, kUpdatesHeader, update_rows);
}

PpoLogs::~PpoLogs() {
  if (episodes_) std::fclose(episodes_);
  if (updates_) std::fclose(updates_);
}

double PpoLogs::average_of_last(size_t window) const {
  if (returns_.empty()) return 0;
  const size_t n = std::min(window, returns_.size());
  double sum = 0;
  for (size_t i = returns_.size() - n; i < returns_.size(); ++i) sum += returns_[i];
  return sum / static_cast<double>(n);
}

void PpoLogs::episode(const EpisodeRecord& e) {
  returns_.push_back(e.total_return);
  std::fprintf(episodes_, "%lld,%u,%u,%.6g,%u,%.6g,%s,%.6g\n", static_cast<long long>(e.ppo_episode), e.env_id,
               e.env_episode, e.total_return, e.steps, e.mean_distance_m, e.end_reason.c_str(), e.env_return);
  std::fflush(episodes_);
}

void PpoLogs::update(const UpdateRow& r) {
  std::fprintf(updates_,
               "%lld,%lld,%llu,%lld,%lld,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%lld,%.6g,%.6g,%.3f,%.3f,%.2f",
               static_cast<long long>(r.update), static_cast<long long>(r.episodes_done),
               static_cast<unsigned long long>(r.env_steps), static_cast<long long>(r.transitions),
               static_cast<long long>(r.episodes_in_update), r.mean_return, r.avg100_return, r.approx_kl, r.clipfrac,
               r.explained_variance, r.policy_loss, r.value_loss, r.actor_lr, r.critic_lr,
               static_cast<long long>(r.update_epochs_run), r.actor_grad_norm, r.critic_grad_norm, r.collect_s,
               r.update_s, r.env_steps_per_s);
  std::fprintf(updates_, ",%d,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g\n", r.actor_trained ? 1 : 0,
               r.explained_variance_after, r.critic_loss_before, r.critic_loss_after, r.advantage_sd,
               r.adv_noise_corr_x, r.adv_noise_corr_y, r.off_best_share, r.actor_step_l2, r.actor_moved_l2,
               r.return_mean, r.return_sd);
  std::fflush(updates_);
}

}  // namespace vpf::trainer
