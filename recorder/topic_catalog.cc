#include "recorder/topic_catalog.h"

#include <cstring>
#include <type_traits>

#include <fastdds/rtps/common/SerializedPayload.h>

namespace vpf::recorder {
namespace {

template <class T>
std::optional<T> decode(const std::vector<uint8_t>& cdr) {
  // Built once per thread: a generated PubSubType's constructor registers type objects,
  // which cost more than the decoding (`vpf replay --episode` decodes every message).
  static thread_local typename TopicTraits<T>::PubSubType type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(static_cast<uint32_t>(cdr.size()));
  std::memcpy(payload.data, cdr.data(), cdr.size());
  payload.length = static_cast<uint32_t>(cdr.size());
  T message;
  if (!type.deserialize(&payload, &message)) return std::nullopt;
  return message;
}

template <class T>
std::optional<uint32_t> episode_from_key(const std::vector<uint8_t>& cdr) {
  auto message = decode<T>(cdr);
  return message ? std::optional<uint32_t>(message->key().episode()) : std::nullopt;
}

std::optional<uint32_t> episode_from_episode(const std::vector<uint8_t>& cdr) {
  auto message = decode<msg::Episode>(cdr);
  return message ? std::optional<uint32_t>(message->episode()) : std::nullopt;
}

std::optional<uint32_t> no_episode(const std::vector<uint8_t>&) { return std::nullopt; }

template <class T>
std::optional<TopicInfo::BatchSource> batch_source_of() {
  if constexpr (std::is_void_v<typename BatchTopic<T>::type>) {
    return std::nullopt;
  } else {
    using Batch = typename BatchTopic<T>::type;
    typename TopicTraits<Batch>::PubSubType type;
    return TopicInfo::BatchSource{std::string(TopicTraits<Batch>::name), type.getName(),
                                  std::string(reader_profile(TopicTraits<Batch>::traffic)), type.m_typeSize};
  }
}

template <class T>
TopicInfo info(std::optional<uint32_t> (*episode_of)(const std::vector<uint8_t>&)) {
  typename TopicTraits<T>::PubSubType type;
  return TopicInfo{std::string(TopicTraits<T>::name),
                   type.getName(),
                   type.m_typeSize,
                   std::string(writer_profile(TopicTraits<T>::traffic)),
                   std::string(reader_profile(TopicTraits<T>::traffic)),
                   episode_of,
                   batch_source_of<T>()};
}

}  // namespace

const std::vector<TopicInfo>& vpf_topics() {
  static const std::vector<TopicInfo> topics = {
      info<msg::Observation>(episode_from_key<msg::Observation>),
      info<msg::Action>(episode_from_key<msg::Action>),
      info<msg::PathState>(episode_from_key<msg::PathState>),
      info<msg::StepResult>(episode_from_key<msg::StepResult>),
      info<msg::RobotState>(episode_from_key<msg::RobotState>),
      info<msg::CameraFrame>(no_episode),
      info<msg::EnvInfo>(no_episode),
      info<msg::Episode>(episode_from_episode),
      info<msg::EnvCommand>(no_episode),
      info<msg::TrainerStatus>(no_episode),
      info<msg::RecorderControl>(no_episode),
      info<msg::RecorderStatus>(no_episode),
  };
  return topics;
}

std::optional<msg::Episode> decode_episode(const std::vector<uint8_t>& cdr) { return decode<msg::Episode>(cdr); }

const TopicInfo* find_topic(const std::string& topic) {
  for (const auto& t : vpf_topics())
    if (t.topic == topic) return &t;
  return nullptr;
}

std::string known_topic_names() {
  std::string names;
  for (const auto& t : vpf_topics()) names += (names.empty() ? "" : ", ") + t.topic;
  return names;
}

}  // namespace vpf::recorder
