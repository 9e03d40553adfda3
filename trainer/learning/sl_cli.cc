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
  // Training (paper §4 defaults): the config's fields (sl_config.cc), then the run's options.
  add_field_options(a, sl_fields(), d);
  a.add_option("memory-format", "channels-last|nchw", "tensor layout for the convolutions [ours: measured]",
               d.channels_last ? "channels-last" : "nchw");
  a.add_option("threads", "N", "CPU threads for libtorch (the default is this machine's core count)",
               std::to_string(std::max(1u, std::thread::hardware_concurrency())));
  a.add_option("out", "DIR", "folder for checkpoints and the loss CSV", "out/sl");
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
  read_field_options(a, sl_fields(), o.config);
  o.config.realism = checked_realism(o.config.realism);
  try {
    parse_cue_kind(o.config.direction_cue, "option '--direction-cue'");
  } catch (const InputError& e) {
    throw UsageError(e.what());  // a flag, not a file: exit 2
  }
  const std::string format = a.get("memory-format");
  if (format != "channels-last" && format != "nchw")
    throw UsageError("option '--memory-format' must be channels-last or nchw, got '" + format + "'");
  o.config.channels_last = format == "channels-last";
  o.config.precision =
      precision_name(parse_precision(o.config.precision, "precision"));  // auto: what this CPU does best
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
