#include "recorder/replay_session.h"

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <memory>
#include <optional>
#include <thread>

#include "foxglove/observation_views.h"
#include "pipeline/batch_writer.h"
#include "pipeline/clock.h"
#include "pipeline/errors.h"
#include "pipeline/stop.h"
#include "pipeline/writer.h"
#include "recorder/control.h"
#include "recorder/mcap/mcap_reader.h"
#include "recorder/observation_decoder.h"
#include "recorder/player_clock.h"
#include "recorder/raw_topic_reader.h"
#include "recorder/raw_type.h"
#include "recorder/topic_catalog.h"

namespace vpf::recorder {
namespace {

struct StopReplay {};  // thrown out of the reader's callback to end playback

// A channel of the file, and the raw writer that plays it.
struct PlayedChannel {
  const TopicInfo* topic = nullptr;
  std::unique_ptr<WriterCore> writer;               // raw bytes, as recorded
  std::unique_ptr<ObservationBatchWriter> batches;  // or, for vpf/observation, batched
  std::unique_ptr<ObservationDecoder> decoder;      // with `batches`
  uint64_t messages = 0;
};

constexpr const char* kObservationTopic = "vpf/observation";

std::map<uint16_t, PlayedChannel> open_channels(const ReplayOptions& options, mcap::McapReader& reader,
                                                Participant& participant) {
  std::map<uint16_t, PlayedChannel> played;
  for (const auto& wanted : options.topics) {
    bool found = false;
    for (const auto& [id, channel] : reader.channels()) found |= channel.topic == wanted;
    if (!found) throw InputError(options.file + ": no channel for topic '" + wanted + "' in this recording");
  }
  for (const auto& [id, channel] : reader.channels()) {
    if (!options.topics.empty() &&
        std::find(options.topics.begin(), options.topics.end(), channel.topic) == options.topics.end())
      continue;
    const TopicInfo* topic = find_topic(channel.topic);
    if (!topic && foxglove::is_foxglove_topic(channel.topic)) continue;  // a view of vpf/observation
    if (!topic) {
      std::fprintf(stderr, "vpf replay: skipping channel '%s': not a vpf topic\n", channel.topic.c_str());
      continue;
    }
    PlayedChannel entry;
    entry.topic = topic;
    if (options.batch_observations && topic->topic == kObservationTopic) {
      entry.batches = std::make_unique<ObservationBatchWriter>(participant);
      entry.decoder = std::make_unique<ObservationDecoder>();
    } else {
      entry.writer = std::make_unique<WriterCore>(participant, raw_topic(participant, *topic), topic->writer_profile);
    }
    played.emplace(id, std::move(entry));
  }
  if (played.empty()) throw InputError(options.file + ": nothing to replay");
  return played;
}

void wait_for_subscribers(const ReplayOptions& options, std::map<uint16_t, PlayedChannel>& played) {
  if (options.wait_subscribers == 0) return;
  // Training reads observations; any channel will do for other selections.
  const PlayedChannel* gate = &played.begin()->second;
  for (auto& [id, channel] : played)
    if (channel.topic->topic == kObservationTopic) gate = &channel;
  if (!options.quiet)
    std::fprintf(stderr, "vpf replay: waiting for %u subscriber(s) of %s (--wait-subscribers 0 to skip)\n",
                 options.wait_subscribers, gate->batches ? "vpf/observation_batch" : gate->topic->topic.c_str());
  const auto timeout = std::chrono::milliseconds(static_cast<int64_t>(options.wait_timeout_s * 1e3));
  const bool matched = gate->batches ? gate->batches->wait_for_readers(options.wait_subscribers, timeout)
                                     : gate->writer->wait_for_readers(options.wait_subscribers, timeout);
  if (!matched && !stop_requested())
    std::fprintf(stderr, "vpf replay: warning: no subscriber after %.0f s, publishing anyway\n",
                 options.wait_timeout_s);
  std::this_thread::sleep_for(std::chrono::milliseconds(200));  // the other topics' readers match too
}

// One recorded message onto its channel: raw, or an observation into its batch.
bool play(PlayedChannel& channel, const mcap::Message& m, RawSample& sample) {
  if (!channel.batches) return channel.writer->write(&sample);
  const msg::Observation* observation = channel.decoder->decode(m.data, m.size);
  if (!observation)
    throw InputError("vpf/observation message at log time " + std::to_string(m.log_time_ns) +
                     " ns is not a valid Observation (" + std::to_string(m.size) + " bytes)");
  return channel.batches->write(*observation);
}

void flush_batches(std::map<uint16_t, PlayedChannel>& played) {
  for (auto& [id, channel] : played)
    if (channel.batches) channel.batches->flush();
}

}  // namespace

ReplaySummary replay(const ReplayOptions& options, Participant& participant) {
  SteadyTimeSource steady_time;
  return replay(options, participant, steady_time);
}

ReplaySummary replay(const ReplayOptions& options, Participant& participant, TimeSource& time) {
  mcap::McapReader reader(options.file);
  auto played = open_channels(options, reader, participant);
  ControlChannel control(participant.options(), "replay", options.file);
  wait_for_subscribers(options, played);

  const mcap::Statistics stats = reader.statistics();
  mcap::ReadFilter filter;
  for (const auto& [id, channel] : played) filter.channel_ids.insert(id);
  filter.start_ns = stats.start_ns + static_cast<uint64_t>(options.start_s * 1e9);
  if (options.end_s >= 0) filter.end_ns = stats.start_ns + static_cast<uint64_t>(options.end_s * 1e9);
  const double selection_s = ((options.end_s >= 0 ? filter.end_ns : stats.end_ns) - filter.start_ns) * 1e-9;

  ReplaySummary summary;
  const int64_t start_ns = steady_clock_ns();
  RawSample sample;
  try {
    PlayerClock clock(time, options.rate);
    do {
      clock.restart();
      int64_t last_poll_ns = 0;
      std::optional<uint64_t> first_log_ns;
      // Controls are polled at most every 20 ms (a poll is a DDS take), also while waiting for
      // a message's time: a slow rate stretches a gap in the recording to many seconds, and a
      // stop or a pause must not wait for it.
      constexpr int64_t kPollPeriodNs = 20'000'000;
      auto obey_controls = [&](double position_s) {
        if (stop_requested() || control.stop_requested()) throw StopReplay{};
        if (!control.paused()) return clock.resume();
        clock.pause();  // the recording's time stands still
        control.publish_status("paused", summary.messages, 0, position_s, selection_s);
      };
      auto wait_until_due = [&](double position_s) {
        for (;;) {
          const int64_t now_ns = time.now_ns();
          if (now_ns - last_poll_ns >= kPollPeriodNs) {
            last_poll_ns = now_ns;
            obey_controls(position_s);
          }
          if (options.max_speed && !clock.paused()) return;
          if (options.max_speed) {
            time.sleep_for_ns(kPollPeriodNs);
            continue;
          }
          if (clock.sleep_until(static_cast<int64_t>(position_s * 1e9), kPollPeriodNs)) return;
        }
      };
      reader.for_each_message(
          [&](const mcap::Message& m) {
            PlayedChannel& channel = played.at(m.channel_id);
            sample.cdr.assign(m.data, m.data + m.size);
            if (options.episode && channel.topic->episode_of(sample.cdr) != options.episode) return;
            if (!first_log_ns) first_log_ns = m.log_time_ns;
            const double position_s = (m.log_time_ns - *first_log_ns) * 1e-9;
            wait_until_due(position_s);
            // Batched images go out before an episode marker: a reader sees them before the END.
            if (channel.topic->topic == "vpf/episode") flush_batches(played);
            if (!play(channel, m, sample)) throw StopReplay{};
            ++channel.messages;
            ++summary.messages;
            control.publish_status("running", summary.messages, 0, position_s, selection_s);
          },
          filter);
      flush_batches(played);
      ++summary.loops;
    } while (options.loop && !stop_requested());
  } catch (const StopReplay&) {
  }
  // One deadline for all channels: a reader that never acknowledges delays the end by 10 s,
  // not 10 s per topic.
  const int64_t acknowledged_by_ns = steady_clock_ns() + 10'000'000'000;
  for (auto& [id, channel] : played) {
    const int64_t left_ns = std::max<int64_t>(0, acknowledged_by_ns - steady_clock_ns());
    const std::chrono::milliseconds left(left_ns / 1'000'000);
    if (channel.batches)
      channel.batches->wait_acknowledged(left);
    else
      channel.writer->wait_acknowledged(left);
    summary.messages_per_topic[channel.topic->topic] += channel.messages;
  }
  summary.wall_s = (steady_clock_ns() - start_ns) * 1e-9;
  control.publish_status("finished", summary.messages, 0, selection_s, selection_s, true);
  return summary;
}

}  // namespace vpf::recorder
