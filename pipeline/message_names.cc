#include "pipeline/message_names.h"

namespace vpf {

const char* end_reason_name(msg::EndReason reason) {
  switch (reason) {
    case msg::END_NONE:
      return "none";
    case msg::END_PATH_COMPLETE:
      return "path_complete";
    case msg::END_OFF_TRACK:
      return "off_track";
    case msg::END_STEP_LIMIT:
      return "step_limit";
    case msg::END_STOPPED:
      return "stopped";
  }
  return "unknown";
}

}  // namespace vpf
