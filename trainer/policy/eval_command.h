#pragma once
// `vpf eval`: a policy (a checkpoint, or the sim's expert) closed loop, paper §7, in the
// in-process simulation or, with --drive-env K, against a running env over DDS
// (env_eval_runner.h): per-run progress on stderr, the eval JSON (vpf_report format), a
// one-screen summary on stdout, optionally the Fig. 8 / Fig. 9 PNGs. Torch-free header.
// `vpf eval --compare A.json B.json` is report::run_compare (eval_main.cc dispatches).

#include <string>

#include "trainer/report/eval_result.h"

namespace vpf::policy {

// argv[0] is the program. Returns the exit code; throws UsageError / InputError like
// every vpf command body (pipeline/command_main.h turns them into one line, 2 / 1).
int run_eval_command(int argc, const char* const* argv);

// The summary block printed at the end ("vpf eval summary: ..."), one screen.
std::string format_eval_summary(const report::EvalResult& result);

}  // namespace vpf::policy
