#include "pipeline/reader.h"

#include <algorithm>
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

namespace {

// A wait-set wait in slices of kStopPollInterval, so that SIGINT/SIGTERM end it: true when a
// condition triggered, false on timeout or stop.
bool wait_in_slices(dds::WaitSet& wait_set, std::chrono::nanoseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  dds::ConditionSeq active;
  while (!stop_requested()) {
    const auto left = deadline - std::chrono::steady_clock::now();
    if (left <= std::chrono::nanoseconds::zero()) return false;
    const auto slice = std::min<std::chrono::nanoseconds>(left, kStopPollInterval);
    if (wait_set.wait(active, eprosima::fastrtps::Duration_t(0, static_cast<uint32_t>(slice.count()))) ==
        ReturnCode_t::RETCODE_OK)
      return true;
  }
  return false;
}

}  // namespace

bool ReaderCore::wait_for_data(std::chrono::nanoseconds timeout) {
  if (!wait_in_slices(wait_set_, timeout)) return false;
  if (batch_wait_.count() > 0) std::this_thread::sleep_for(batch_wait_);
  return true;
}

AnyReaderWait::AnyReaderWait(std::vector<ReaderCore*> readers) : readers_(std::move(readers)) {
  // A reader's condition may be attached to several wait sets: its own stays in use.
  for (ReaderCore* r : readers_) wait_set_.attach_condition(r->raw()->get_statuscondition());
}

AnyReaderWait::~AnyReaderWait() {
  for (ReaderCore* r : readers_) wait_set_.detach_condition(r->raw()->get_statuscondition());
}

bool AnyReaderWait::wait(std::chrono::nanoseconds timeout) { return wait_in_slices(wait_set_, timeout); }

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
