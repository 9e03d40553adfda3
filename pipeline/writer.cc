#include "pipeline/writer.h"

#include <thread>

#include <fastrtps/types/TypesBase.h>
#include <fastdds/dds/core/status/PublicationMatchedStatus.hpp>

#include "pipeline/errors.h"
#include "pipeline/stop.h"

namespace vpf {

namespace dds = eprosima::fastdds::dds;
using eprosima::fastrtps::types::ReturnCode_t;

WriterCore::WriterCore(Participant& participant, dds::Topic* topic, std::string_view profile)
    : participant_(participant), topic_name_(topic->get_name()) {
  writer_ = participant_.publisher()->create_datawriter_with_profile(topic, std::string(profile));
  if (!writer_)
    throw InputError("could not create a DDS writer for " + topic_name_ + " with profile '" + std::string(profile) +
                     "'");
}

WriterCore::~WriterCore() {
  if (writer_) participant_.publisher()->delete_datawriter(writer_);
}

bool WriterCore::write(void* sample) {
  const auto give_up = std::chrono::steady_clock::now() + kWriteGiveUp;
  // Fast DDS 2.9: DataWriter::write(void*) returns bool (true = written).
  while (!writer_->write(sample)) {
    ++blocked_writes_;
    if (stop_requested()) return false;
    if (std::chrono::steady_clock::now() > give_up)
      throw InputError("DDS write on " + topic_name_ + " blocked for " + std::to_string(kWriteGiveUp.count()) +
                       " s: a reliable reader stopped taking samples");
  }
  return true;
}

size_t WriterCore::matched_readers() const {
  dds::PublicationMatchedStatus status;
  writer_->get_publication_matched_status(status);
  return static_cast<size_t>(status.current_count);
}

bool WriterCore::wait_for_readers(size_t count, std::chrono::milliseconds timeout) const {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (matched_readers() < count) {
    if (stop_requested() || std::chrono::steady_clock::now() > deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return true;
}

bool WriterCore::wait_acknowledged(std::chrono::milliseconds timeout) const {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < deadline) {
    const auto slice = std::chrono::duration_cast<std::chrono::nanoseconds>(kStopPollInterval);
    eprosima::fastrtps::Duration_t wait(0, static_cast<uint32_t>(slice.count()));
    if (writer_->wait_for_acknowledgments(wait) == ReturnCode_t::RETCODE_OK) return true;
    if (stop_requested()) return false;
  }
  return false;
}

}  // namespace vpf
