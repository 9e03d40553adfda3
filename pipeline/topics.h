#pragma once
// Every vpf topic in one place: its name, its generated type and its traffic class
// (which selects the QoS profiles of vpf_dds_profiles.xml). Code never hard-codes QoS.

#include <string_view>

#include "idl/vpf_topics.h"
#include "idl/vpf_topicsPubSubTypes.h"

namespace vpf {

enum class TrafficClass {
  image_stream,  // opt-in: stream over data-sharing (faster; lost wake-ups, see the profile file)
  stream,        // training data: reliable, lossless
  batch_stream,  // stream of batches (vpf/observation_batch): lossless, fewer and larger samples
  event,         // episode markers, status: reliable, transient-local
  command,       // env commands: reliable
};

template <class T>
struct TopicTraits;  // specialised below, one per topic

#define VPF_TOPIC(Type, topic_name, traffic_class)                    \
  template <>                                                         \
  struct TopicTraits<msg::Type> {                                     \
    using PubSubType = msg::Type##PubSubType;                         \
    static constexpr std::string_view name = topic_name;              \
    static constexpr std::string_view type_name = "vpf::msg::" #Type; \
    static constexpr TrafficClass traffic = traffic_class;            \
  };

VPF_TOPIC(Observation, "vpf/observation", TrafficClass::stream)
VPF_TOPIC(ObservationBatch, "vpf/observation_batch", TrafficClass::batch_stream)
VPF_TOPIC(Action, "vpf/action", TrafficClass::stream)
VPF_TOPIC(PathState, "vpf/path_state", TrafficClass::stream)
VPF_TOPIC(StepResult, "vpf/step_result", TrafficClass::stream)
VPF_TOPIC(RobotState, "vpf/robot_state", TrafficClass::stream)
VPF_TOPIC(CameraFrame, "vpf/camera_frame", TrafficClass::stream)
VPF_TOPIC(EnvInfo, "vpf/env_info", TrafficClass::event)
VPF_TOPIC(Episode, "vpf/episode", TrafficClass::event)
VPF_TOPIC(EnvCommand, "vpf/env_command", TrafficClass::command)
VPF_TOPIC(TrainerStatus, "vpf/trainer_status", TrafficClass::event)
VPF_TOPIC(RecorderControl, "vpf/recorder_control", TrafficClass::command)
VPF_TOPIC(RecorderStatus, "vpf/recorder_status", TrafficClass::event)

#undef VPF_TOPIC

// Whether a topic's type object goes out in discovery (pipeline/participant.h says why not).
template <class T>
constexpr bool announces_type_object = TopicTraits<T>::traffic != TrafficClass::batch_stream;

// A topic whose samples may also come K at a time on a batch topic (its readers read both).
template <class T>
struct BatchTopic {
  using type = void;
};
template <>
struct BatchTopic<msg::Observation> {
  using type = msg::ObservationBatch;
};

std::string_view writer_profile(TrafficClass traffic);
std::string_view reader_profile(TrafficClass traffic);
constexpr std::string_view kMonitorReaderProfile = "vpf_monitor_reader";

}  // namespace vpf
