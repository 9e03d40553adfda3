// Writer -> reader round trips: every byte, sequence number and time comes back, in
// log-time order, for each compression; plus filters, statistics, info and CRC-32 itself.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "recorder/mcap/crc32.h"
#include "recorder/mcap/mcap_info.h"
#include "recorder/mcap/mcap_reader.h"
#include "recorder/mcap/mcap_writer.h"
#include "recorder/mcap/testing/mcap_test_files.h"

namespace vpf::mcap {
namespace {

using testing::OwnedMessage;

constexpr const char* kIdl = "module vpf { struct Observation { unsigned long step; }; };";

// Three channels on two schemas, interleaved times, sizes from 0 bytes to 100 KB, small
// chunks so the file holds many; returns what was written, in write order.
std::vector<OwnedMessage> write_sample(const std::string& file, Compression compression,
                                       uint64_t chunk_size_bytes = 64 * 1024) {
  WriterOptions options;
  options.compression = compression;
  options.chunk_size_bytes = chunk_size_bytes;
  McapWriter writer(file, options);
  uint16_t obs = writer.add_schema("vpf::Observation", "omgidl", kIdl);
  uint16_t act = writer.add_schema("vpf::Action", "omgidl", "module vpf { struct Action {}; };");
  uint16_t channels[3] = {writer.add_channel(obs, "vpf/observation", "cdr", {{"qos", "reliable"}}),
                          writer.add_channel(act, "vpf/action", "cdr"),
                          writer.add_channel(act, "vpf/action_explore", "cdr", {{"source", "explore"}})};
  const size_t sizes[] = {0, 1, 17, 12344, 100000, 300};
  std::vector<OwnedMessage> written;
  for (uint32_t i = 0; i < 600; ++i) {
    OwnedMessage m;
    m.channel_id = channels[i % 3];
    m.sequence = i / 3 + 1;
    m.log_time_ns = 1'000'000'000ull + 1000ull * i;  // increasing, shared by the three topics
    m.publish_time_ns = m.log_time_ns - 250 - i % 7;
    m.data = testing::payload(i, sizes[i % 6]);
    writer.write_message(m.channel_id, m.sequence, m.log_time_ns, m.publish_time_ns, m.data.data(), m.data.size());
    written.push_back(std::move(m));
    if (i == 100) writer.write_metadata("run", {{"seed", "42"}, {"robot", "irb4600"}});
  }
  writer.write_metadata("end", {});
  EXPECT_EQ(writer.message_count(), 600u);
  writer.close();
  return written;
}

class RoundTrip : public ::testing::TestWithParam<Compression> {};

TEST_P(RoundTrip, EveryByteSequenceAndTimeComesBack) {
  testing::ScratchDir dir("roundtrip");
  const std::string file = dir.file("run.mcap");
  std::vector<OwnedMessage> written = write_sample(file, GetParam());

  McapReader reader(file);
  EXPECT_TRUE(reader.has_summary());
  EXPECT_EQ(reader.library(), "vpf");
  EXPECT_EQ(reader.profile(), "");
  ASSERT_EQ(reader.schemas().size(), 2u);
  EXPECT_EQ(reader.schemas().at(1).name, "vpf::Observation");
  EXPECT_EQ(reader.schemas().at(1).encoding, "omgidl");
  EXPECT_EQ(reader.schemas().at(1).data, kIdl);
  ASSERT_EQ(reader.channels().size(), 3u);
  EXPECT_EQ(reader.channels().at(1).topic, "vpf/observation");
  EXPECT_EQ(reader.channels().at(1).message_encoding, "cdr");
  EXPECT_EQ(reader.channels().at(1).metadata.at("qos"), "reliable");
  EXPECT_EQ(reader.channels().at(3).schema_id, 2);

  std::vector<OwnedMessage> read;
  reader.for_each_message([&](const Message& m) { read.push_back(testing::own(m)); });
  EXPECT_TRUE(read == written);  // written in log-time order already

  Statistics stats = reader.statistics();
  EXPECT_EQ(stats.message_count, 600u);
  EXPECT_EQ(stats.channel_message_counts.at(1), 200u);
  EXPECT_EQ(stats.channel_message_counts.at(3), 200u);
  EXPECT_EQ(stats.start_ns, written.front().log_time_ns);
  EXPECT_EQ(stats.end_ns, written.back().log_time_ns);
  EXPECT_GT(stats.chunk_count, 10u);
  EXPECT_EQ(stats.chunk_count, reader.chunks().size());
  EXPECT_EQ(stats.chunks_by_compression.at(std::string(compression_name(GetParam()))), stats.chunk_count);
  EXPECT_EQ(stats.metadata_count, 2u);

  std::vector<Metadata> metadata = reader.metadata();
  ASSERT_EQ(metadata.size(), 2u);
  EXPECT_EQ(metadata[0].name, "run");
  EXPECT_EQ(metadata[0].entries.at("robot"), "irb4600");
  EXPECT_TRUE(metadata[1].entries.empty());
}

INSTANTIATE_TEST_SUITE_P(AllCompressions, RoundTrip,
                         ::testing::Values(Compression::none, Compression::lz4, Compression::zstd),
                         [](const auto& info) {
                           std::string name(compression_name(info.param));
                           return name.empty() ? std::string("none") : name;
                         });

TEST(McapReader, FiltersByTopicChannelAndTime) {
  testing::ScratchDir dir("filter");
  const std::string file = dir.file("run.mcap");
  std::vector<OwnedMessage> written = write_sample(file, Compression::zstd);

  ReadFilter by_topic;
  by_topic.topics = {"vpf/action"};
  by_topic.start_ns = written[90].log_time_ns;
  by_topic.end_ns = written[299].log_time_ns;
  std::vector<OwnedMessage> expected;
  for (size_t i = 90; i <= 299; ++i) {
    if (written[i].channel_id == 2) expected.push_back(written[i]);
  }
  EXPECT_TRUE(testing::read_all(file, by_topic) == expected);

  ReadFilter by_id;
  by_id.channel_ids = {3};
  by_id.topics = {"vpf/observation"};
  std::vector<OwnedMessage> got = testing::read_all(file, by_id);
  EXPECT_EQ(got.size(), 400u);
  for (const auto& m : got) EXPECT_NE(m.channel_id, 2);
}

TEST(McapReader, DeliversLogTimeOrderAcrossOverlappingChunksKeepingFileOrderForTies) {
  testing::ScratchDir dir("order");
  const std::string file = dir.file("order.mcap");
  {
    WriterOptions options;
    options.chunk_size_bytes = 200;  // a chunk every few messages
    McapWriter writer(file, options);
    uint16_t ch = writer.add_channel(0, "t", "cdr");
    // Times go down and up again, with repeats, so chunks overlap and ties abound.
    const uint64_t times[] = {50, 40, 40, 10, 60, 40, 30, 30, 70, 10, 40, 20, 90, 40, 5, 40};
    for (uint32_t seq = 0; seq < 16; ++seq) {
      uint8_t byte = static_cast<uint8_t>(seq);
      writer.write_message(ch, seq, times[seq], 0, &byte, 1);
      if (seq % 5 == 4) writer.flush();
    }
  }
  std::vector<OwnedMessage> got = testing::read_all(file);
  ASSERT_EQ(got.size(), 16u);
  for (size_t i = 1; i < got.size(); ++i) {
    ASSERT_LE(got[i - 1].log_time_ns, got[i].log_time_ns);
    if (got[i - 1].log_time_ns == got[i].log_time_ns) {
      EXPECT_LT(got[i - 1].sequence, got[i].sequence) << "ties must keep file order";
    }
  }
}

TEST(McapWriter, EmptyRecordingIsAValidFile) {
  testing::ScratchDir dir("empty");
  const std::string file = dir.file("empty.mcap");
  McapWriter(file, {}).close();
  McapReader reader(file);
  EXPECT_EQ(reader.statistics().message_count, 0u);
  EXPECT_TRUE(testing::read_all(file).empty());
  McapInfo i = info(file);
  EXPECT_EQ(i.message_count, 0u);
  EXPECT_EQ(i.duration_ns, 0u);
}

TEST(McapWriter, ReusesIdenticalSchemasAndChannelsAndCountsBytes) {
  testing::ScratchDir dir("dedupe");
  McapWriter writer(dir.file("d.mcap"), {});
  uint16_t a = writer.add_schema("A", "omgidl", "x");
  EXPECT_EQ(writer.add_schema("A", "omgidl", "x"), a);
  EXPECT_NE(writer.add_schema("A", "omgidl", "y"), a);
  uint16_t c = writer.add_channel(a, "t", "cdr");
  EXPECT_EQ(writer.add_channel(a, "t", "cdr"), c);
  EXPECT_NE(writer.add_channel(a, "t", "cdr", {{"k", "v"}}), c);
  uint64_t before = writer.bytes_written();
  std::vector<uint8_t> data(1000, 7);
  writer.write_message(c, 1, 1, 1, data.data(), data.size());
  EXPECT_EQ(writer.bytes_written(), before);  // still in the open chunk
  writer.flush();
  EXPECT_GT(writer.bytes_written(), before + 1000);
}

TEST(McapInfo, SummarisesTopicsCountsTimesAndCompression) {
  testing::ScratchDir dir("info");
  const std::string file = dir.file("run.mcap");
  write_sample(file, Compression::lz4);
  McapInfo i = info(file);
  EXPECT_EQ(i.file_size_bytes, std::filesystem::file_size(file));
  EXPECT_EQ(i.message_count, 600u);
  EXPECT_EQ(i.duration_ns, 599u * 1000u);
  ASSERT_EQ(i.topics.size(), 3u);
  EXPECT_EQ(i.topics[0].topic, "vpf/observation");
  EXPECT_EQ(i.topics[0].schema_name, "vpf::Observation");
  EXPECT_EQ(i.topics[0].schema_encoding, "omgidl");
  EXPECT_EQ(i.topics[2].message_count, 200u);
  EXPECT_EQ(i.chunks_by_compression.at("lz4"), i.chunk_count);
  EXPECT_LT(i.chunk_compressed_bytes, i.chunk_uncompressed_bytes + i.chunk_count * 64);
  ASSERT_EQ(i.metadata.size(), 2u);
}

TEST(Crc32, MatchesTheStandardCheckValueAndCombines) {
  const std::string text = "123456789";
  EXPECT_EQ(crc32(text.data(), text.size()), 0xCBF43926u);
  std::vector<uint8_t> bytes = testing::payload(3, 100000);
  for (size_t split : {0u, 1u, 7u, 4096u, 99999u, 100000u}) {
    uint32_t a = crc32(bytes.data(), split);
    uint32_t b = crc32(bytes.data() + split, bytes.size() - split);
    EXPECT_EQ(crc32_combine(a, b, bytes.size() - split), crc32(bytes.data(), bytes.size()));
    uint32_t streamed =
        crc32_update(crc32_update(kCrc32Init, bytes.data(), split), bytes.data() + split, bytes.size() - split);
    EXPECT_EQ(crc32_final(streamed), crc32(bytes.data(), bytes.size()));
  }
}

}  // namespace
}  // namespace vpf::mcap
