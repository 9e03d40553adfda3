#pragma once
// The command line of `vpf train sl`: options (each default with its source) and
// their translation into SlConfig, CollectOptions and the run's own settings.
// Torch-free.

#include <string>

#include "pipeline/cli_args.h"
#include "trainer/data/expert_collector.h"
#include "trainer/learning/sl_config.h"

namespace vpf::trainer {

struct SlRunOptions {
  SlConfig config;
  CollectOptions collect;
  std::string out_dir = "out/sl";
  std::string resume_file;  // non-empty: continue from this checkpoint
  bool epochs_given = false, checkpoint_at_given = false;
  bool precision_given = false;  // --precision overrides a resumed checkpoint's
  int threads = 1;
  bool publish_status = true;
  bool quiet = false;
};

void add_sl_options(CliArgs& args);
SlRunOptions sl_options_from(const CliArgs& args);  // throws UsageError for bad values

}  // namespace vpf::trainer
