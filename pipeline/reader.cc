#include "pipeline/reader.h"

#include <algorithm>
#include <thread>
#include <thread>

#include <fastdds/dds/core/condition/StatusCondition.hpp>
#include <fastdds/dds/core/status/BaseStatus.hpp>
#include <fastdds/dds/core/status/SubscriptionMatchedStatus.hpp>

#include "pipeline/errors.h"
#include "pipeline/stop.h"

namespace vpf {

namespace dds = eprosima::fastdds::dds;
using eprosima::fastrtps::types::ReturnCode_t;

ReaderCore::ReaderCore(Participant& participant, dds::Topic* topic, std::string_view profile)
    : participant_(participant), topic_name_(topic->get_name()) {
  reader_ = participant_.subscriber()->create_datareader_with_profile(topic, std::string(profile));
  if (!reader_)
    throw InputError("could not create a DDS reader for " + topic_name_ + " with profile '" +
                     std::string(profile) + "'");
  dds::StatusCondition& condition = reader_->get_statuscondition();
  condition.set_enabled_statuses(dds::StatusMask::data_available());
  wait_set_.attach_condition(condition);
}

ReaderCore::~ReaderCore() {
  if (!reader_) return;
  wait_set_.detach_condition(reader_->get_statuscondition());
  participant_.subscriber()->delete_datareader(reader_);
}

bool ReaderCore::wait_for_data(std::chrono::nanoseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  dds::ConditionSeq active;
  while (!stop_requested()) {
    const auto left = deadline - std::chrono::steady_clock::now();
    if (left <= std::chrono::nanoseconds::zero()) return false;
    const auto slice = std::min<std::chrono::nanoseconds>(left, kStopPollInterval);
    eprosima::fastrtps::Duration_t wait(0, static_cast<uint32_t>(slice.count()));
    if (wait_set_.wait(active, wait) == ReturnCode_t::RETCODE_OK) {
      if (batch_wait_.count() > 0) std::this_thread::sleep_for(batch_wait_);
      return true;
    }
  }
  return false;
}

size_t ReaderCore::matched_writers() const {
  dds::SubscriptionMatchedStatus status;
  reader_->get_subscription_matched_status(status);
  return static_cast<size_t>(status.current_count);
}

bool ReaderCore::wait_for_writers(size_t count, std::chrono::milliseconds timeout) const {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (matched_writers() < count) {
    if (stop_requested() || std::chrono::steady_clock::now() > deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return true;
}

uint64_t ReaderCore::lost_samples() const {
  dds::SampleLostStatus status;
  reader_->get_sample_lost_status(status);
  return static_cast<uint64_t>(status.total_count);
}

}  // namespace vpf
