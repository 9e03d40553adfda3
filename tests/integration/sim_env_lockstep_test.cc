// `vpf sim --mode env` answers actions in lock step: one StepResult per Action of the
// current step, then the next Observation; actions for other steps or other env ids
// are ignored; a reset targets one env id; CLOSE ends the process.
// An idle env (no episode running) still drains vpf/action, so one env running long
// episodes never blocks the trainer's action writer through another env's full reader.
// DDS domains: 111, 116.
#include <gtest/gtest.h>

#include <cmath>
#include <optional>

#include "pipeline/writer.h"
#include "sim_publisher/env/messages.h"
#include "task/path/builtin_paths.h"
#include "tests/integration/child_process.h"
#include "tests/integration/dds_test_support.h"

namespace vpf::testing {
namespace {

constexpr uint32_t kDomain = 111;

msg::Action action_for(const msg::StepKey& key, const Eigen::Vector2d& step_m) {
  msg::Action a;
  a.key(key);
  a.dx_m(step_m.x());
  a.dy_m(step_m.y());
  a.frame(msg::FRAME_WORKBENCH);
  a.source(msg::SOURCE_POLICY);
  return a;
}

template <class T>
std::optional<T> next_for_env(Reader<T>& reader, uint32_t env_id, std::vector<uint32_t>& other_envs) {
  std::optional<T> found;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while (!found && std::chrono::steady_clock::now() < deadline) {
    reader.take_each(
        [&](const Sample<T>& s) {
          if (s.data.key().env_id() == env_id && !found)
            found = s.data;
          else if (s.data.key().env_id() != env_id)
            other_envs.push_back(s.data.key().env_id());
        },
        std::chrono::milliseconds(20), 1);
  }
  return found;
}

TEST(SimEnvLockstep, DrivenStepByStepToThePathEnd) {
  Participant participant(test_dds(kDomain));
  Writer<msg::EnvCommand> commands(participant);
  Writer<msg::Action> actions(participant);
  Reader<msg::Observation> observations(participant);
  Reader<msg::StepResult> results(participant);
  Reader<msg::Episode> episodes(participant);

  ChildProcess env1("vpf-sim", {"--mode", "env", "--env-id", "1", "--path", "test", "--domain", domain_arg(kDomain)});
  ChildProcess env2("vpf-sim", {"--mode", "env", "--env-id", "2", "--path", "test", "--domain", domain_arg(kDomain)});
  ASSERT_TRUE(commands.wait_for_readers(2, std::chrono::seconds(20)));
  ASSERT_TRUE(actions.wait_for_readers(2, std::chrono::seconds(20)));
  ASSERT_TRUE(observations.wait_for_writers(2, std::chrono::seconds(20)));

  msg::EnvCommand bad_reset;  // names a file that does not exist: refused, env 2 keeps running
  bad_reset.env_id(2);
  bad_reset.kind(msg::COMMAND_RESET);
  bad_reset.path("/nonexistent/path.csv");
  ASSERT_TRUE(commands.write(bad_reset));

  msg::EnvCommand reset;
  reset.env_id(2);
  reset.kind(msg::COMMAND_RESET);
  reset.path("test");
  reset.direction(+1);
  reset.seed(5);
  reset.mode(msg::MODE_EVAL);
  ASSERT_TRUE(commands.write(reset));

  const task::Path path = task::builtin_test_path();
  std::vector<uint32_t> other_envs;
  uint32_t steps = 0;
  for (;; ++steps) {
    auto obs = next_for_env(observations, 2, other_envs);
    ASSERT_TRUE(obs) << "no observation for step " << steps << "\n" << env2.stderr_text();
    ASSERT_EQ(obs->key().step(), steps);
    if (steps == 3) {  // an answer to an old step, and a non-finite action, must be ignored
      ASSERT_TRUE(actions.write(action_for(sim::step_key(2, obs->key().episode(), 1), {0.05, 0.05})));
      ASSERT_TRUE(actions.write(action_for(obs->key(), {NAN, 0.0})));
    }
    // Act as the expert from what the observation says of the TCP.
    const size_t target = std::min<size_t>(steps + 1, path.waypoints_m.size() - 1);
    const Eigen::Vector2d step = path.waypoints_m[target] - Eigen::Vector2d(obs->tcp().x_m(), obs->tcp().y_m());
    ASSERT_TRUE(actions.write(action_for(obs->key(), step)));
    auto result = next_for_env(results, 2, other_envs);
    ASSERT_TRUE(result) << "no step result for step " << steps;
    ASSERT_EQ(result->key().step(), steps);
    EXPECT_LT(result->distance_m(), 0.002);
    EXPECT_DOUBLE_EQ(result->reward(), 10.0);
    if (result->done() || result->truncated()) {
      EXPECT_EQ(result->reason(), msg::END_PATH_COMPLETE);
      break;
    }
  }
  EXPECT_GE(steps + 1, path.waypoints_m.size() - 2);
  EXPECT_TRUE(other_envs.empty()) << "env 1 published although only env 2 was reset";

  std::vector<Sample<msg::Episode>> eps;
  collect<msg::Episode>(
      episodes, eps, [&] { return eps.size() >= 2; }, std::chrono::seconds(10));
  ASSERT_EQ(eps.size(), 2u);
  EXPECT_EQ(eps[1].data.event(), msg::EPISODE_END);
  EXPECT_EQ(eps[1].data.env_id(), 2u);

  msg::EnvCommand close;
  close.env_id(msg::ALL_ENVS);
  close.kind(msg::COMMAND_CLOSE);
  ASSERT_TRUE(commands.write(close));
  EXPECT_EQ(env1.wait(std::chrono::seconds(20)), 0) << env1.stderr_text();
  EXPECT_EQ(env2.wait(std::chrono::seconds(20)), 0) << env2.stderr_text();
  EXPECT_NE(env2.stdout_text().find("stale actions ignored 1"), std::string::npos) << env2.stdout_text();
  EXPECT_NE(env2.stdout_text().find("non-finite actions ignored 1"), std::string::npos) << env2.stdout_text();
  EXPECT_NE(env2.stdout_text().find("resets refused 1"), std::string::npos) << env2.stdout_text();
  EXPECT_NE(env2.stderr_text().find("/nonexistent/path.csv"), std::string::npos) << env2.stderr_text();
}

// PPO's last episode ran on env 1 for > 256 steps while env 0 waited for a reset that the
// finished budget never sent: env 0's reader (KEEP_ALL, 256 samples) filled with env 1's
// actions and the reliable writer blocked until the trainer gave up (30 s).
TEST(SimEnvLockstep, IdleEnvsDrainActionsMeantForOthers) {
  Participant participant(test_dds(116));
  Writer<msg::Action> actions(participant);
  ChildProcess idle("vpf-sim", {"--mode", "env", "--env-id", "0", "--path", "test", "--domain", domain_arg(116)});
  ASSERT_TRUE(actions.wait_for_readers(1, std::chrono::seconds(20)));
  msg::StepKey key;
  key.env_id(1);  // another env: the idle one must take these and drop them
  for (uint32_t step = 0; step < 1500; ++step) {
    key.step(step);
    bool written = false;
    ASSERT_NO_THROW(written = actions.write(action_for(key, {0.01, 0.0}))) << "blocked at action " << step;
    ASSERT_TRUE(written);
  }
  EXPECT_TRUE(actions.wait_acknowledged(std::chrono::seconds(10)));
  EXPECT_TRUE(idle.running()) << idle.stderr_text();
}

}  // namespace
}  // namespace vpf::testing
