#pragma once
// ppo_diagnostics.png: the per-update diagnostics of `vpf train ppo` (ppo_log.csv), four
// panels stacked in one PNG, against the update number:
//   1. explained variance before and after the update (goal: > 0.5; <= 0: no better
//      than a constant)
//   2. critic loss before and after the update (log scale, the critic's own units)
//   3. what the policy gradient sees: share of steps off Eq. 9's best band, and the
//      correlation of the advantage with the exploration noise per action component
//   4. how far the actor moved: this update (L2 of the weight change) and in total
//      from the start (a random walk grows like sqrt(updates), consistent steps linearly)
// Throws std::runtime_error naming the CSV (missing, malformed, missing column) or the PNG.

#include <string>

namespace vpf::report {

void plot_ppo_diagnostics(const std::string& ppo_log_csv, const std::string& png_file);

}  // namespace vpf::report
