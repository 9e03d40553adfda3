#pragma once
// One DDS participant per process, built from the vpf profile file.
// Construction order follows Fast DDS: participant -> publisher/subscriber -> types
// and topics (created on first use) -> writers/readers (pipeline/writer.h, reader.h).
// Writers and readers must be destroyed before their Participant.

#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <typeinfo>

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include "pipeline/dds_options.h"
#include "pipeline/topics.h"

namespace vpf {

class Participant {
 public:
  explicit Participant(const DdsOptions& options);
  ~Participant();
  Participant(const Participant&) = delete;
  Participant& operator=(const Participant&) = delete;

  template <class T>
  eprosima::fastdds::dds::Topic* topic() {
    using Traits = TopicTraits<T>;
    return topic_for(std::string(Traits::name), [] {
      auto* type = new typename Traits::PubSubType();
      // Fast DDS 2.9 crashes (TypeObjectFactory::get_array_identifier) in every process
      // that discovers an endpoint whose announced type object holds an array of structs;
      // such types (ObservationBatch) announce their name only.
      if constexpr (!announces_type_object<T>) {
        type->auto_fill_type_object(false);
        type->auto_fill_type_information(false);
      }
      return eprosima::fastdds::dds::TypeSupport(type);
    });
  }

  // A topic with a type support of the caller's (the recorder's raw types). The first
  // call for a name decides its type; later calls return the same topic.
  eprosima::fastdds::dds::Topic* topic(const std::string& name, eprosima::fastdds::dds::TypeSupport type) {
    return topic_for(name, [&] { return type; });
  }

  eprosima::fastdds::dds::Publisher* publisher() { return publisher_; }
  eprosima::fastdds::dds::Subscriber* subscriber() { return subscriber_; }
  const DdsOptions& options() const { return options_; }

 private:
  template <class MakeType>
  eprosima::fastdds::dds::Topic* topic_for(const std::string& name, MakeType make_type);
  eprosima::fastdds::dds::Topic* create_topic(const std::string& name, eprosima::fastdds::dds::TypeSupport type);
  [[noreturn]] static void throw_type_support_clash(const std::string& name);

  DdsOptions options_;
  eprosima::fastdds::dds::DomainParticipant* participant_ = nullptr;
  eprosima::fastdds::dds::Publisher* publisher_ = nullptr;
  eprosima::fastdds::dds::Subscriber* subscriber_ = nullptr;
  std::mutex topics_mutex_;
  std::map<std::string, eprosima::fastdds::dds::Topic*> topics_;
  std::map<std::string, std::string> topic_support_;  // C++ type of each topic's TypeSupport
};

template <class MakeType>
eprosima::fastdds::dds::Topic* Participant::topic_for(const std::string& name, MakeType make_type) {
  std::lock_guard lock(topics_mutex_);
  eprosima::fastdds::dds::TypeSupport type = make_type();
  const std::string support = typeid(*type.get()).name();
  if (auto it = topics_.find(name); it != topics_.end()) {
    // One participant holds one topic per name: a typed and a raw (recorder) view of the
    // same topic would make one side serialize the other's samples.
    if (topic_support_[name] != support) throw_type_support_clash(name);
    return it->second;
  }
  topic_support_[name] = support;
  return create_topic(name, type);
}

}  // namespace vpf
