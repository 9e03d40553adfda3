// Files without a summary (other writers may omit it) are indexed by one linear scan:
// chunked or not, the reader delivers the same messages, statistics and metadata.
#include <gtest/gtest.h>

#include <string>

#include "recorder/mcap/crc32.h"
#include "recorder/mcap/mcap_reader.h"
#include "recorder/mcap/mcap_records.h"
#include "recorder/mcap/mcap_writer.h"
#include "recorder/mcap/testing/mcap_test_files.h"

namespace vpf::mcap {
namespace {

using testing::OwnedMessage;

void append(std::vector<uint8_t>& out, const ByteBuffer& b) { out.insert(out.end(), b.data(), b.data() + b.size()); }

// Ends `bytes` (a data section, DataEnd included) with a Footer that announces no summary.
void append_footer_without_summary(std::vector<uint8_t>& bytes) {
  ByteBuffer tail;
  encode_footer(tail, Footer{0, 0, 0});
  tail.append(kMagic, kMagicSize);
  append(bytes, tail);
}

TEST(McapLinear, FileWithoutSummaryReadsLikeTheIndexedOne) {
  testing::ScratchDir dir("linear");
  const std::string indexed = dir.file("indexed.mcap");
  {
    WriterOptions options;
    options.compression = Compression::lz4;
    options.chunk_size_bytes = 8 * 1024;
    McapWriter writer(indexed, options);
    uint16_t s = writer.add_schema("S", "omgidl", "struct S {};");
    uint16_t a = writer.add_channel(s, "a", "cdr");
    uint16_t b = writer.add_channel(0, "b", "cdr");
    for (uint32_t i = 0; i < 200; ++i) {
      std::vector<uint8_t> data = testing::payload(i, 100 + i * 13);
      writer.write_message(i % 3 ? a : b, i, 5000 - 10 * (i % 50) + i * 3, i, data.data(), data.size());
    }
    writer.write_metadata("calibration", {{"fx", "320"}});
  }
  std::vector<uint8_t> bytes = testing::read_bytes(indexed);
  const uint64_t summary_start = load_le<uint64_t>(bytes.data() + bytes.size() - 37 + 9);
  bytes.resize(summary_start);
  append_footer_without_summary(bytes);
  const std::string plain = dir.file("plain.mcap");
  testing::write_bytes(plain, bytes);

  McapReader a(indexed);
  McapReader b(plain);
  EXPECT_TRUE(a.has_summary());
  EXPECT_FALSE(b.has_summary());
  EXPECT_EQ(b.schemas().size(), 1u);
  EXPECT_EQ(b.channels().size(), 2u);
  EXPECT_EQ(b.chunks().size(), a.chunks().size());
  Statistics sa = a.statistics();
  Statistics sb = b.statistics();
  EXPECT_EQ(sb.message_count, 200u);
  EXPECT_EQ(sb.channel_message_counts, sa.channel_message_counts);
  EXPECT_EQ(sb.start_ns, sa.start_ns);
  EXPECT_EQ(sb.end_ns, sa.end_ns);
  EXPECT_EQ(sb.chunks_by_compression, sa.chunks_by_compression);
  ASSERT_EQ(b.metadata().size(), 1u);
  EXPECT_EQ(b.metadata()[0].entries.at("fx"), "320");
  std::vector<OwnedMessage> from_a = testing::read_all(indexed);
  std::vector<OwnedMessage> from_b = testing::read_all(plain);
  EXPECT_EQ(from_a.size(), 200u);
  EXPECT_TRUE(from_a == from_b);
  for (size_t i = 1; i < from_b.size(); ++i) {
    ASSERT_LE(from_b[i - 1].log_time_ns, from_b[i].log_time_ns);
  }
}

TEST(McapLinear, MessagesOutsideChunksAreReadInLogTimeOrder) {
  // Header, Schema, Channel, then bare Message records: what an unchunked writer produces.
  ByteBuffer b;
  b.append(kMagic, kMagicSize);
  encode_header(b, Header{"x-test", "hand-made"});
  encode_schema(b, Schema{1, "S", "omgidl", "struct S {};"});
  encode_channel(b, Channel{4, 1, "bare", "cdr", {}});
  const uint64_t times[] = {30, 10, 20, 10};
  for (uint32_t i = 0; i < 4; ++i) {
    size_t at = begin_record(b, Op::message);
    b.put_u16(4);
    b.put_u32(i);
    b.put_u64(times[i]);
    b.put_u64(times[i]);
    b.put_u8(static_cast<uint8_t>(0xA0 + i));
    end_record(b, at);
  }
  encode_data_end(b, crc32(b.data(), b.size()));
  std::vector<uint8_t> bytes(b.data(), b.data() + b.size());
  append_footer_without_summary(bytes);
  testing::ScratchDir dir("bare");
  const std::string file = dir.file("bare.mcap");
  testing::write_bytes(file, bytes);

  McapReader reader(file);
  EXPECT_EQ(reader.profile(), "x-test");
  EXPECT_EQ(reader.channels().at(4).topic, "bare");
  std::vector<OwnedMessage> got = testing::read_all(file);
  ASSERT_EQ(got.size(), 4u);
  EXPECT_EQ(got[0].sequence, 1u);  // t=10, first in file
  EXPECT_EQ(got[1].sequence, 3u);  // t=10, second in file
  EXPECT_EQ(got[2].sequence, 2u);
  EXPECT_EQ(got[3].sequence, 0u);
  EXPECT_EQ(got[3].data, std::vector<uint8_t>{0xA0});
  EXPECT_EQ(reader.statistics().message_count, 4u);
}

}  // namespace
}  // namespace vpf::mcap
