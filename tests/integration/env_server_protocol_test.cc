// The env protocol's one implementation (env_server/) against a scripted backend that, like
// the robot, answers "not yet" for a while before each observation and each step: lock
// step, stale and non-finite actions dropped, a reset mid-episode ends it as stopped,
// refused resets (the backend's reason, other conventions) say why on vpf/env_info without
// using up an episode number, a failed observation ends the episode as stopped, and CLOSE.
// Both `vpf sim --mode env` and `vpf gateway` are this server with another backend.
// DDS domains: 184, 185.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <thread>

#include "env_server/env_server.h"
#include "pipeline/errors.h"
#include "pipeline/writer.h"
#include "tests/integration/dds_test_support.h"

namespace vpf::testing {
namespace {

// Each observation and each step needs `polls_per_answer` polls; the episode completes the
// path after `steps_to_complete` steps; observation number `fail_observation` fails.
class ScriptedBackend : public env::EnvBackend {
 public:
  int polls_per_answer = 3;
  std::uint32_t steps_to_complete = 3;
  int fail_observation = -1;
  std::vector<msg::EndReason> ended;
  std::vector<msg::Action> applied;

  const char* kind() const override { return "scripted"; }
  std::string log_prefix() const override { return "scripted env"; }
  Conventions conventions() const override {
    Conventions c;
    c.heading = "follow";
    c.camera_footprint_m = 0.096;
    return c;
  }
  std::string conventions_owner() const override { return "this scripted env"; }
  env::EpisodeStart begin(const env::EpisodeRequest& r) override {
    if (r.path == "no-such-path") throw InputError("no-such-path: no such file");
    steps_ = 0;
    waited_ = 0;
    return {r.path.empty() ? "default" : r.path, r.direction};
  }
  env::Readiness observe(const msg::StepKey& key, msg::Observation& out,
                         std::optional<msg::PathState>& path_state) override {
    if (waited_++ < polls_per_answer) return env::Readiness::kNotYet;
    waited_ = 0;
    if (observations_++ == fail_observation) return env::Readiness::kFailed;
    out.stamp_ns(1000 * key.step());
    out.pixels()[0] = static_cast<std::uint8_t>(key.step());
    path_state.emplace();
    path_state->progress(steps_ / double(steps_to_complete));
    return env::Readiness::kReady;
  }
  void start_step(const msg::Action& a) override { applied.push_back(a); }
  std::optional<env::StepReport> finish_step() override {
    if (waited_++ < polls_per_answer) return std::nullopt;
    waited_ = 0;
    ++steps_;
    env::StepReport r;
    r.outcome.reward = 1.0;
    r.outcome.distance_m = 0.001 * steps_;
    r.outcome.progress = steps_ / double(steps_to_complete);
    if (steps_ == steps_to_complete) r.outcome.reason = msg::END_PATH_COMPLETE;
    r.stamp_ns = 1000 * steps_;
    return r;
  }
  void end(msg::EndReason reason) override { ended.push_back(reason); }
  env::EpisodeMeasures measures() const override { return {2.5, 0.75}; }
  std::string failure() const override { return "the scripted camera stopped"; }

 private:
  std::uint32_t steps_ = 0;
  int waited_ = 0, observations_ = 0;
};

// The server polled on a thread of its own, as vpf sim and vpf gateway poll it.
class ServedEnv {
 public:
  ServedEnv(std::uint32_t domain, ScriptedBackend& backend)
      : participant_(test_dds(domain)), server_(options(), participant_, backend), thread_([this] {
          while (!stop_ && !server_.closed()) server_.poll();
        }) {}
  ~ServedEnv() {
    stop_ = true;
    thread_.join();
  }
  const env::EnvServer& server() const { return server_; }
  bool wait_closed() {
    for (int i = 0; i < 200 && !server_.closed(); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(10));
    return server_.closed();
  }

 private:
  static env::EnvServerOptions options() {
    env::EnvServerOptions o;
    o.env_id = 7;
    o.action_wait = o.idle_wait = std::chrono::milliseconds(2);
    return o;
  }
  Participant participant_;
  env::EnvServer server_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

// The trainer's side of the protocol.
struct Driver {
  explicit Driver(std::uint32_t domain)
      : participant(test_dds(domain)),
        commands(participant),
        actions(participant),
        observations(participant),
        results(participant),
        path_states(participant),
        episodes(participant),
        env_info(participant) {
    EXPECT_TRUE(commands.wait_for_readers(1, std::chrono::seconds(10)));
    EXPECT_TRUE(actions.wait_for_readers(1, std::chrono::seconds(10)));
    EXPECT_TRUE(env_info.wait_for_writers(1, std::chrono::seconds(10)));
  }
  void reset(const std::string& path, const std::string& conventions = "") {
    msg::EnvCommand c;
    c.env_id(7);
    c.kind(msg::COMMAND_RESET);
    c.path(path);
    c.direction(+1);
    c.policy_conventions(conventions);
    commands.write(c);
  }
  void close() {
    msg::EnvCommand c;
    c.env_id(7);
    c.kind(msg::COMMAND_CLOSE);
    commands.write(c);
  }
  void act(std::uint32_t episode, std::uint32_t step, double dx_m = 0.01) {
    msg::Action a;
    a.key().env_id(7);
    a.key().episode(episode);
    a.key().step(step);
    a.dx_m(dx_m);
    actions.write(a);
  }
  template <class T>
  std::optional<T> next(Reader<T>& reader, std::chrono::milliseconds timeout = std::chrono::seconds(5)) {
    Sample<T> s;
    if (!reader.take_one(s, timeout)) return std::nullopt;
    return s.data;
  }
  // The newest env_info within the timeout whose refusal satisfies `want`.
  std::optional<msg::EnvInfo> info_where(const std::function<bool(const std::string&)>& want) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
    while (std::chrono::steady_clock::now() < deadline)
      if (auto i = next(env_info, std::chrono::milliseconds(50)); i && want(i->refused())) return i;
    return std::nullopt;
  }

  Participant participant;
  Writer<msg::EnvCommand> commands;
  Writer<msg::Action> actions;
  Reader<msg::Observation> observations;
  Reader<msg::StepResult> results;
  Reader<msg::PathState> path_states;
  Reader<msg::Episode> episodes;
  Reader<msg::EnvInfo> env_info;
};

TEST(EnvServerProtocol, ServesAnAsynchronousBackendInLockStep) {
  ScriptedBackend backend;
  ServedEnv env(184, backend);
  Driver d(184);
  const auto info = d.next(d.env_info);
  ASSERT_TRUE(info);
  EXPECT_EQ(info->kind(), "scripted");
  EXPECT_EQ(info->heading(), "follow");

  d.reset("");
  const auto begin = d.next(d.episodes);
  ASSERT_TRUE(begin);
  EXPECT_EQ(begin->event(), msg::EPISODE_BEGIN);
  EXPECT_EQ(begin->episode(), 0u);
  EXPECT_EQ(begin->path_name(), "default");
  for (std::uint32_t step = 0; step < 3; ++step) {
    const auto state = d.next(d.path_states);
    const auto obs = d.next(d.observations);
    ASSERT_TRUE(obs && state) << "step " << step;
    EXPECT_EQ(obs->key().step(), step);
    EXPECT_EQ(obs->key().env_id(), 7u);
    EXPECT_EQ(state->key().step(), step);
    EXPECT_EQ(obs->pixels()[0], step);
    if (step == 1) {  // neither of these is this step's answer
      d.act(0, 5);
      d.act(0, 1, std::nan(""));
      EXPECT_FALSE(d.next(d.results, std::chrono::milliseconds(300))) << "a stale or NaN action was stepped";
    }
    d.act(0, step);
    const auto result = d.next(d.results);
    ASSERT_TRUE(result) << "step " << step;
    EXPECT_EQ(result->key().step(), step);
    EXPECT_DOUBLE_EQ(result->distance_m(), 0.001 * (step + 1));
    EXPECT_EQ(result->done(), step == 2);
  }
  const auto end = d.next(d.episodes);
  ASSERT_TRUE(end);
  EXPECT_EQ(end->event(), msg::EPISODE_END);
  EXPECT_EQ(end->reason(), msg::END_PATH_COMPLETE);
  EXPECT_EQ(end->steps(), 3u);
  EXPECT_DOUBLE_EQ(end->total_reward(), 3.0);
  EXPECT_DOUBLE_EQ(end->mean_distance_m(), 0.002);
  EXPECT_DOUBLE_EQ(end->energy_j(), 2.5);
  EXPECT_DOUBLE_EQ(end->duration_s(), 0.75);
  EXPECT_FALSE(d.next(d.observations, std::chrono::milliseconds(200))) << "an observation after the end";
  EXPECT_EQ(env.server().counters().stale_actions, 1u);
  EXPECT_EQ(env.server().counters().invalid_actions, 1u);
  EXPECT_EQ(backend.applied.size(), 3u);
  EXPECT_EQ(backend.ended, std::vector<msg::EndReason>{msg::END_PATH_COMPLETE});

  d.close();
  EXPECT_TRUE(env.wait_closed());
}

TEST(EnvServerProtocol, ResetsRefusalsAndFailuresKeepTheEnvServing) {
  ScriptedBackend backend;
  backend.fail_observation = 2;  // the third observation: episode 1's first
  ServedEnv env(185, backend);
  Driver d(185);

  // A reset mid-episode ends it as stopped (no step: no distance) and numbers the next on.
  d.reset("a");
  ASSERT_TRUE(d.next(d.observations));
  d.reset("b");
  const auto b0 = d.next(d.episodes), e0 = d.next(d.episodes), b1 = d.next(d.episodes);
  ASSERT_TRUE(b0 && e0 && b1);
  EXPECT_EQ(e0->event(), msg::EPISODE_END);
  EXPECT_EQ(e0->reason(), msg::END_STOPPED);
  EXPECT_EQ(e0->steps(), 0u);
  EXPECT_TRUE(std::isnan(e0->mean_distance_m()));
  EXPECT_EQ(b1->episode(), 1u);
  EXPECT_EQ(b1->path_name(), "b");
  const auto obs = d.next(d.observations);
  ASSERT_TRUE(obs);
  EXPECT_EQ(obs->key().episode(), 1u);

  // Refusals: the backend's reason, then the policy's conventions; each one line on env_info.
  d.reset("no-such-path");
  const auto e1 = d.next(d.episodes);
  ASSERT_TRUE(e1);
  EXPECT_EQ(e1->reason(), msg::END_STOPPED);  // the running episode ends all the same
  auto refused = d.info_where([](const std::string& r) { return r.find("no-such-path") != std::string::npos; });
  EXPECT_TRUE(refused) << "the backend's refusal is not on vpf/env_info";
  d.reset("c", "heading=fixed;camera_footprint_m=0.096");
  refused = d.info_where([](const std::string& r) { return r.find("heading") != std::string::npos; });
  ASSERT_TRUE(refused) << "a conventions mismatch is not on vpf/env_info";
  EXPECT_NE(refused->refused().find("this scripted env"), std::string::npos) << refused->refused();
  EXPECT_FALSE(d.next(d.episodes, std::chrono::milliseconds(200))) << "a refused reset began an episode";

  // An accepted reset clears the refusal; refused resets used no episode number. Its first
  // observation is scripted to fail: the episode ends as stopped and the env goes on.
  d.reset("c", "heading=follow;camera_footprint_m=0.096");
  EXPECT_TRUE(d.info_where([](const std::string& r) { return r.empty(); }));
  const auto b2 = d.next(d.episodes), e2 = d.next(d.episodes);
  ASSERT_TRUE(b2 && e2);
  EXPECT_EQ(b2->episode(), 2u);
  EXPECT_EQ(e2->reason(), msg::END_STOPPED);
  EXPECT_EQ(env.server().counters().refused_resets, 2u);
  d.reset("d");
  const auto b3 = d.next(d.episodes);
  ASSERT_TRUE(b3);
  EXPECT_EQ(b3->episode(), 3u);
  EXPECT_TRUE(d.next(d.observations));
}

}  // namespace
}  // namespace vpf::testing
