#include "trainer/nets/precision.h"

#include <ATen/autocast_mode.h>

#include "pipeline/cpu_features.h"
#include "pipeline/errors.h"
#include "pipeline/log.h"

namespace vpf::trainer {

namespace {

// Once per process: the choice is parsed again by each update.
void warn_once_if_emulated() {
  static bool warned = false;
  if (warned || cpu_has_native_bf16()) return;
  warned = true;
  log_warning(emulated_bf16_warning());
}

}  // namespace

Precision parse_precision(const std::string& text, const std::string& option) {
  if (text == "fp32") return Precision::fp32;
  if (text == "bf16") {
    warn_once_if_emulated();
    return Precision::bf16;
  }
  if (text == "auto") return cpu_has_native_bf16() ? Precision::bf16 : Precision::fp32;
  throw UsageError("option '--" + option + "' must be auto, fp32 or bf16, got '" + text + "'");
}

std::string precision_name(Precision p) { return p == Precision::bf16 ? "bf16" : "fp32"; }

AutocastScope::AutocastScope(Precision p) {
  if (p != Precision::bf16) return;
  active_ = true;
  was_enabled_ = at::autocast::is_cpu_enabled();
  at::autocast::set_autocast_cpu_dtype(at::kBFloat16);
  at::autocast::set_cpu_enabled(true);
  at::autocast::increment_nesting();
}

AutocastScope::~AutocastScope() {
  if (!active_) return;
  // The cache holds bf16 copies of the weights; they are stale after an optimiser step.
  if (at::autocast::decrement_nesting() == 0) at::autocast::clear_cache();
  at::autocast::set_cpu_enabled(was_enabled_);
}

}  // namespace vpf::trainer
