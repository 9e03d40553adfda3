#pragma once
// Names of the IDL's enumerations as every vpf output spells them (logs, JSON, tables).

#include "idl/vpf_topics.h"

namespace vpf {

// "none", "path_complete", "off_track", "step_limit", "stopped".
const char* end_reason_name(msg::EndReason reason);

}  // namespace vpf
