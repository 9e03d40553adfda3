#include "trainer/learning/sl_command.h"

#include <ATen/Parallel.h>

#include <cstdio>
#include <filesystem>

#include "pipeline/command_main.h"
#include "pipeline/conventions.h"
#include "pipeline/duration_text.h"
#include "pipeline/errors.h"
#include "pipeline/participant.h"
#include "pipeline/stop.h"
#include "trainer/data/status_publisher.h"
#include "trainer/learning/checkpoint.h"
#include "trainer/learning/loss_csv.h"
#include "trainer/learning/sl_cli.h"
#include "trainer/learning/sl_training.h"

namespace vpf::trainer {
namespace {

std::string checkpoint_name(const std::string& dir, int64_t epochs_done) {
  char name[48];
  std::snprintf(name, sizeof name, "/actor_sl_epoch%04lld.ckpt", static_cast<long long>(epochs_done));
  return dir + name;
}

// A fresh state (split seeded, scaling fitted on the training split) or the checkpoint's.
std::unique_ptr<SlState> make_state(const SlRunOptions& o, const ExpertSamples& samples) {
  const std::string& data_frame = samples.action_frame;
  if (o.resume_file.empty()) {
    SlConfig config = o.config;
    config.action_frame = data_frame;
    config.conventions = samples.conventions;
    return std::make_unique<SlState>(config, OutputScaling());
  }
  std::unique_ptr<SlState> state = load_sl_checkpoint(o.resume_file);
  if (state->config.action_frame != data_frame)
    throw InputError("checkpoint '" + o.resume_file + "' learnt " + state->config.action_frame +
                     "-frame actions, but the expert now sends " + data_frame + "-frame actions");
  const std::string mismatch = convention_mismatch(conventions_from_text(state->config.conventions, o.resume_file),
                                                   conventions_from_text(samples.conventions, "vpf/env_info"));
  if (!mismatch.empty())
    throw InputError("checkpoint '" + o.resume_file +
                     "' learnt under other conventions than the expert data now: " + mismatch);
  if (state->config.conventions.empty()) state->config.conventions = samples.conventions;
  if (o.epochs_given) state->config.epochs = o.config.epochs;
  if (o.checkpoint_at_given) state->config.checkpoint_at = o.config.checkpoint_at;
  if (o.precision_given) state->config.precision = o.config.precision;
  state->config.eval_batch_size = o.config.eval_batch_size;
  return state;
}

}  // namespace

int run_sl_command(int argc, const char* const* argv) {
  CliArgs args("vpf train sl",
               "Supervised learning of the actor (paper §4) from expert pairs received over DDS.\n"
               "  vpf sim --mode expert --path train &  vpf train sl --episodes 1 --out out/sl\n"
               "  vpf replay RUN.mcap --max-speed &     vpf train sl --episodes 2\n"
               "  vpf train sl --resume out/sl/actor_sl_epoch0250.ckpt   (continue to --epochs)");
  add_dds_options(args);
  add_sl_options(args);
  if (!args.parse(argc, argv)) return kExitOk;
  const SlRunOptions o = sl_options_from(args);
  at::set_num_threads(o.threads);  // libtorch defaults to 1 thread here (measured here)
  install_stop_signals();

  std::error_code error;
  std::filesystem::create_directories(o.out_dir, error);
  if (error) throw InputError("--out: cannot create folder '" + o.out_dir + "': " + error.message());
  if (!o.resume_file.empty()) read_checkpoint_info(o.resume_file);  // a bad checkpoint fails before collecting

  Participant participant(dds_options_from(args, "vpf train"));
  std::unique_ptr<StatusPublisher> status;
  if (o.publish_status) status = std::make_unique<StatusPublisher>(participant);
  ExpertCollector collector(participant, o.collect);
  if (!o.quiet)
    std::fprintf(stderr, "vpf train sl: domain %u, waiting for expert data on vpf/observation + vpf/action\n",
                 participant.options().domain_id);
  const ExpertSamples samples = collector.collect();
  const CollectStats& cs = collector.stats();
  std::fprintf(stderr,
               "vpf train sl: collected %zu pairs (%s-frame actions) from %u complete episode(s) in %.1f s "
               "(stop: %s; %llu unpaired, %llu non-expert actions ignored)\n",
               samples.size(), samples.action_frame.empty() ? "no" : samples.action_frame.c_str(), cs.episodes_complete,
               cs.wall_s, cs.stop_reason.c_str(), static_cast<unsigned long long>(cs.unpaired),
               static_cast<unsigned long long>(cs.non_expert_actions));
  if (stop_requested()) return kExitError;
  if (samples.size() < 2)
    throw InputError("only " + std::to_string(samples.size()) + " expert pair(s) arrived; need at least 2 to train");

  std::unique_ptr<SlState> state = make_state(o, samples);
  if (samples.conventions.empty())
    std::fprintf(stderr,
                 "vpf train sl: warning: no vpf/env_info came with the data, so the checkpoint records no conventions "
                 "(heading, camera footprint, ...) and eval cannot check them\n");
  const auto [train, test] = split_dataset(to_dataset(samples), state->config.test_fraction, state->config.seed);
  if (o.resume_file.empty()) state->scaling = fit_output_scaling(train);
  const SlData data(train, test, state->scaling);
  std::fprintf(stderr,
               "vpf train sl: %lld train / %lld test samples, %d thread(s), epochs %lld..%lld\n  %s\n  config: ",
               static_cast<long long>(train.size()), static_cast<long long>(test.size()), o.threads,
               static_cast<long long>(state->epochs_done), static_cast<long long>(state->config.epochs - 1),
               state->scaling.describe().c_str());
  std::string config_line = to_text(state->config);
  for (char& ch : config_line) ch = ch == '\n' ? ';' : ch;
  std::fprintf(stderr, "%s\n", config_line.c_str());

  LossCsv csv(o.out_dir + "/sl_losses.csv", o.resume_file.empty() ? -1 : state->epochs_done);
  const int64_t first_epoch = state->epochs_done;
  double seconds_sum = 0;
  std::string last_checkpoint;
  SlHooks hooks;
  hooks.should_stop = [] { return stop_requested(); };
  hooks.on_epoch = [&](const SlEpochStats& s, SlState& st) {
    csv.write(s);
    seconds_sum += s.seconds;
    const double eta_s = seconds_sum / (st.epochs_done - first_epoch) * (st.config.epochs - st.epochs_done);
    if (!o.quiet)
      std::fprintf(stderr,
                   "vpf train sl: epoch %lld/%lld lr %.1e  train %.5f (%.2f mm)  test %.5f (%.2f mm)  %.1f s, "
                   "%.0f samples/s, ETA %s\n",
                   static_cast<long long>(s.epoch + 1), static_cast<long long>(st.config.epochs), s.learning_rate,
                   s.train_loss, s.train_mae_m * 1e3, s.test_loss, s.test_mae_m * 1e3, s.seconds,
                   s.seconds > 0 ? s.train_samples / s.seconds : 0.0, duration_text(eta_s).c_str());
    if (status)
      status->publish({"sl", static_cast<uint32_t>(st.epochs_done), static_cast<uint32_t>(st.config.epochs),
                       s.train_loss, s.test_loss, 0.0, s.learning_rate, 0.0, eta_s});
    if (st.epochs_done == st.config.checkpoint_at || st.epochs_done == st.config.epochs) {
      last_checkpoint = checkpoint_name(o.out_dir, st.epochs_done);
      save_sl_checkpoint(last_checkpoint, st);
      if (!o.quiet) std::fprintf(stderr, "vpf train sl: checkpoint %s\n", last_checkpoint.c_str());
    }
  };
  train_supervised(*state, data, hooks);
  if (stop_requested() && state->epochs_done > first_epoch &&
      last_checkpoint != checkpoint_name(o.out_dir, state->epochs_done)) {
    last_checkpoint = checkpoint_name(o.out_dir, state->epochs_done);  // keep the work done before SIGINT
    save_sl_checkpoint(last_checkpoint, *state);
  }
  std::printf("vpf train sl summary: %zu pairs, epochs %lld..%lld in %s, loss CSV %s, checkpoint %s\n", samples.size(),
              static_cast<long long>(first_epoch), static_cast<long long>(state->epochs_done - 1),
              duration_text(seconds_sum).c_str(), csv.file().c_str(),
              last_checkpoint.empty() ? "(none)" : last_checkpoint.c_str());
  return stop_requested() ? kExitError : kExitOk;
}

}  // namespace vpf::trainer
