#include "pipeline/participant.h"

#include <filesystem>
#include <mutex>
#include <set>

#include <fastrtps/types/TypesBase.h>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/log/Log.hpp>

#include "pipeline/errors.h"
#include "pipeline/log.h"

namespace vpf {

namespace dds = eprosima::fastdds::dds;
using eprosima::fastrtps::types::ReturnCode_t;

namespace {

// Each profile file is parsed once per process: loading one twice would redefine its
// profiles. Several files may be loaded (their profile names must differ).
void load_profiles_once(const std::string& file) {
  static std::mutex mutex;
  static std::set<std::string> loaded;
  std::lock_guard lock(mutex);
  if (loaded.count(file)) return;
  if (!std::filesystem::exists(file))
    throw InputError("DDS profile file '" + file +
                     "' does not exist (vpf's data folder: VPF_DATA_DIR, or share/vpf "
                     "beside the executables' bin/; see pipeline/data_paths.h)");
  if (dds::DomainParticipantFactory::get_instance()->load_XML_profiles_file(file) != ReturnCode_t::RETCODE_OK)
    throw InputError("DDS profile file '" + file + "' could not be parsed");
  loaded.insert(file);
}

}  // namespace

Participant::Participant(const DdsOptions& options) : options_(options) {
  // The project's QoS profiles; a --dds-profiles file adds participants (DDS Security
  // identities, other transports) or overrides nothing it does not name. A program
  // outside the vpf tree (built on the installed package) has no share/vpf beside it and
  // names vpf's installed profile file itself.
  const std::string defaults = default_profiles_file();
  const bool own_file = !options_.profiles_file.empty() && options_.profiles_file != defaults;
  if (!own_file || std::filesystem::exists(defaults)) load_profiles_once(defaults);
  if (own_file) load_profiles_once(options_.profiles_file);
  // --verbose: Fast DDS's warnings and notes too (its default is errors only).
  if (log_enabled(LogLevel::debug)) dds::Log::SetVerbosity(dds::Log::Kind::Info);
  auto* factory = dds::DomainParticipantFactory::get_instance();
  dds::DomainParticipantQos qos;
  if (factory->get_participant_qos_from_profile(options_.participant_profile, qos) != ReturnCode_t::RETCODE_OK)
    throw InputError("DDS participant profile '" + options_.participant_profile + "' is not defined in '" +
                     options_.profiles_file + "' (try vpf_local or vpf_network)");
  qos.name(options_.participant_name);
  if (!options_.discovery_servers.empty()) use_discovery_servers(options_.discovery_servers, qos);
  participant_ = factory->create_participant(options_.domain_id, qos);
  if (!participant_)
    throw InputError("could not create a DDS participant on domain " + std::to_string(options_.domain_id) +
                     " with profile '" + options_.participant_profile + "'");
  publisher_ = participant_->create_publisher(dds::PUBLISHER_QOS_DEFAULT);
  subscriber_ = participant_->create_subscriber(dds::SUBSCRIBER_QOS_DEFAULT);
  if (!publisher_ || !subscriber_) throw InputError("could not create a DDS publisher/subscriber");
}

Participant::~Participant() {
  if (!participant_) return;
  participant_->delete_contained_entities();
  dds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
}

void Participant::throw_type_support_clash(const std::string& name) {
  throw InputError("DDS topic " + name + " is already used with another type support in this participant");
}

dds::Topic* Participant::create_topic(const std::string& name, dds::TypeSupport type) {
  if (type.register_type(participant_) != ReturnCode_t::RETCODE_OK)
    throw InputError("could not register DDS type " + type.get_type_name());
  dds::Topic* topic = participant_->create_topic(name, type.get_type_name(), dds::TOPIC_QOS_DEFAULT);
  if (!topic) throw InputError("could not create DDS topic " + name);
  topics_[name] = topic;
  return topic;
}

}  // namespace vpf
