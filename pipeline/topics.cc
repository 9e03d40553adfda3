#include "pipeline/topics.h"

namespace vpf {

std::string_view writer_profile(TrafficClass traffic) {
  switch (traffic) {
    case TrafficClass::image_stream:
      return "vpf_image_stream_writer";
    case TrafficClass::stream:
      return "vpf_stream_writer";
    case TrafficClass::batch_stream:
      return "vpf_batch_stream_writer";
    case TrafficClass::event:
      return "vpf_event_writer";
    case TrafficClass::command:
      return "vpf_command_writer";
  }
  return "vpf_stream_writer";
}

std::string_view reader_profile(TrafficClass traffic) {
  switch (traffic) {
    case TrafficClass::image_stream:
      return "vpf_image_stream_reader";
    case TrafficClass::stream:
      return "vpf_stream_reader";
    case TrafficClass::batch_stream:
      return "vpf_batch_stream_reader";
    case TrafficClass::event:
      return "vpf_event_reader";
    case TrafficClass::command:
      return "vpf_command_reader";
  }
  return "vpf_stream_reader";
}

}  // namespace vpf
