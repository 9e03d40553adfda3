#include "trainer/learning/sl_cli.h"

#include <thread>

#include "pipeline/errors.h"
#include "trainer/learning/realism_option.h"
#include "trainer/nets/precision.h"

namespace vpf::trainer {
namespace {

int64_t at_least(const CliArgs& args, const std::string& name, int64_t minimum) {
  const int64_t value = args.get_int(name);
  if (value < minimum)
    throw UsageError("option '--" + name + "' must be >= " + std::to_string(minimum) + ", got '" + args.get(name) +
                     "'");
  return value;
}

double in_range(const CliArgs& args, const std::string& name, double lo, double hi) {
  const double value = args.get_double(name);
  if (!(value >= lo && value <= hi))
    throw UsageError("option '--" + name + "' must be in [" + std::to_string(lo) + ", " + std::to_string(hi) +
                     "], got '" + args.get(name) + "'");
  return value;
}

}  // namespace

void add_sl_options(CliArgs& a) {
  const SlConfig d;
  const CollectOptions c;
  // Data collection from DDS.
  a.add_option("episodes", "N", "collect this many complete expert episodes (0: until idle or --samples)",
               std::to_string(c.episodes));
  a.add_option("samples", "N", "stop collecting at N (image, action) pairs (0: no limit)", "0");
  a.add_option("idle-timeout", "S", "stop collecting after S seconds without data", "5");
  a.add_option("wait-timeout", "S", "give up when no data arrives within S seconds", "60");
  // Training (paper §4 defaults).
  a.add_option("epochs", "N", "total epochs (paper §4: 500)", std::to_string(d.epochs));
  a.add_option("checkpoint-at", "N", "also checkpoint after N epochs (paper §4/§6: 250; 0: none)",
               std::to_string(d.checkpoint_at));
  a.add_option("batch-size", "N", "minibatch size (paper §4: 32)", std::to_string(d.batch_size));
  a.add_option("test-fraction", "F", "share of samples held out for the test loss (paper §4: 0.1)", "0.1");
  a.add_option("brightness", "F", "random brightness change of up to +-F (paper §4: 0.1)", "0.1");
  a.add_option("seed", "N", "seed of weights, split, shuffling and augmentation [ours]", std::to_string(d.seed));
  a.add_option("memory-format", "channels-last|nchw", "tensor layout for the convolutions [ours: measured]",
               d.channels_last ? "channels-last" : "nchw");
  a.add_option("precision", "auto|fp32|bf16",
               "training passes in fp32, or bf16 by CPU autocast (weights stay fp32); auto: bf16 where the CPU "
               "has native bfloat16 (AVX-512 BF16, AMX) [ours: measured, docs/benchmarks.md]",
               "auto");
  a.add_option("threads", "N", "CPU threads for libtorch (the default is this machine's core count)",
               std::to_string(std::max(1u, std::thread::hardware_concurrency())));
  a.add_option("out", "DIR", "folder for checkpoints and the loss CSV", "out/sl");
  a.add_option("realism", "NAME[:KEY=V,..]",
               "the --realism of the sim the data comes from, recorded in the checkpoint ('help' lists them)", "ideal");
  a.add_option("direction-cue", "none|previous-step",
               "also give the actor the previous step's direction (for --heading fixed: one image of a line "
               "does not say which way) [ours]",
               d.direction_cue);
  a.add_option("cue-jitter-deg", "DEG", "turn each training sample's cue by up to +-DEG [ours]",
               std::to_string(static_cast<int>(d.cue_jitter_deg)));
  a.add_option("resume", "CHECKPOINT", "continue training from this checkpoint (its config, scaling, epoch)");
  a.add_switch("no-status", "do not publish vpf/trainer_status");
  a.add_switch("quiet", "no progress lines");
}

SlRunOptions sl_options_from(const CliArgs& a) {
  SlRunOptions o;
  o.collect.episodes = static_cast<uint32_t>(at_least(a, "episodes", 0));
  o.collect.max_samples = static_cast<uint64_t>(at_least(a, "samples", 0));
  o.collect.idle_timeout_s = in_range(a, "idle-timeout", 0.05, 86400);
  o.collect.wait_timeout_s = in_range(a, "wait-timeout", 0.05, 86400);
  if (o.collect.episodes == 0 && o.collect.max_samples == 0 && !a.has("idle-timeout"))
    throw UsageError("with '--episodes 0' give '--samples N' or '--idle-timeout S' to say when collection ends");
  o.config.epochs = at_least(a, "epochs", 1);
  o.config.checkpoint_at = at_least(a, "checkpoint-at", 0);
  o.config.batch_size = at_least(a, "batch-size", 1);
  o.config.test_fraction = in_range(a, "test-fraction", 0.001, 0.5);
  o.config.brightness = in_range(a, "brightness", 0, 0.9);
  o.config.seed = a.get_uint("seed");
  o.config.realism = checked_realism(a.get("realism"));
  o.config.direction_cue = a.get("direction-cue");
  try {
    parse_cue_kind(o.config.direction_cue, "option '--direction-cue'");
  } catch (const InputError& e) {
    throw UsageError(e.what());  // a flag, not a file: exit 2
  }
  o.config.cue_jitter_deg = in_range(a, "cue-jitter-deg", 0, 90);
  const std::string format = a.get("memory-format");
  if (format != "channels-last" && format != "nchw")
    throw UsageError("option '--memory-format' must be channels-last or nchw, got '" + format + "'");
  o.config.channels_last = format == "channels-last";
  o.config.precision = precision_name(parse_precision(a.get("precision"), "precision"));
  o.threads = static_cast<int>(at_least(a, "threads", 1));
  o.out_dir = a.get("out");
  o.resume_file = a.get("resume");
  o.epochs_given = a.has("epochs");
  o.checkpoint_at_given = a.has("checkpoint-at");
  o.precision_given = a.has("precision");
  o.publish_status = !a.get_switch("no-status");
  o.quiet = o.collect.quiet = a.get_switch("quiet");
  return o;
}

}  // namespace vpf::trainer
