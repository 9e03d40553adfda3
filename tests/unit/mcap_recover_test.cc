// recover(): a recording cut short anywhere gives back exactly the messages of its
// complete chunks, never a corrupt one; a killed writer loses only what it had not
// flushed; a size-limited disk leaves the flushed part recoverable.
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <string>

#include "recorder/mcap/mcap_reader.h"
#include "recorder/mcap/mcap_recover.h"
#include "recorder/mcap/mcap_writer.h"
#include "recorder/mcap/testing/mcap_test_files.h"

namespace vpf::mcap {
namespace {

using testing::OwnedMessage;

constexpr uint32_t kPerFlush = 5;

OwnedMessage make_message(uint32_t i) {
  uint16_t channel = static_cast<uint16_t>(1 + i % 2);
  return OwnedMessage{channel, i, 1000ull * i, 1000ull * i - 7, testing::payload(i, i % 2 ? 3000 : 700)};
}

void write(McapWriter& writer, const OwnedMessage& m) {
  writer.write_message(m.channel_id, m.sequence, m.log_time_ns, m.publish_time_ns, m.data.data(), m.data.size());
}

// Two channels; every kPerFlush messages a flush, so chunk k holds messages [5k, 5k + 5).
std::vector<OwnedMessage> write_flushed(const std::string& file, Compression compression, uint32_t count) {
  WriterOptions options;
  options.compression = compression;
  McapWriter writer(file, options);
  uint16_t schema = writer.add_schema("S", "omgidl", "struct S {};");
  writer.add_channel(schema, "a", "cdr");
  writer.add_channel(schema, "b", "cdr", {{"k", "v"}});
  writer.write_metadata("run", {{"seed", "1"}});
  std::vector<OwnedMessage> written;
  for (uint32_t i = 0; i < count; ++i) {
    written.push_back(make_message(i));
    write(writer, written.back());
    if ((i + 1) % kPerFlush == 0) writer.flush();
  }
  writer.close();
  return written;
}

class RecoverTruncated : public ::testing::TestWithParam<Compression> {};

TEST_P(RecoverTruncated, EveryKilobyteBoundaryGivesExactlyTheCompleteChunks) {
  testing::ScratchDir dir("recover_cut");
  const std::string whole = dir.file("whole.mcap");
  std::vector<OwnedMessage> written = write_flushed(whole, GetParam(), 100);
  std::vector<uint8_t> bytes = testing::read_bytes(whole);
  std::vector<ChunkInfo> chunks = McapReader(whole).chunks();
  ASSERT_EQ(chunks.size(), 20u);

  // Cuts after the DataEnd record only lose the summary, which recover() rebuilds.
  const uint64_t summary_start = load_le<uint64_t>(bytes.data() + bytes.size() - 37 + 9);
  const std::string cut = dir.file("cut.mcap");
  const std::string fixed = dir.file("fixed.mcap");
  for (size_t size = 1024; size <= bytes.size() + 1023; size += 1024) {
    size = std::min(size, bytes.size());
    testing::write_bytes(cut, bytes.data(), size);
    RecoverResult result = recover(cut, fixed);

    size_t complete = 0;
    for (const ChunkInfo& c : chunks) complete += c.offset + c.length <= size ? 1 : 0;
    std::vector<OwnedMessage> expected(written.begin(), written.begin() + complete * kPerFlush);
    std::vector<OwnedMessage> got = testing::read_all(fixed);
    ASSERT_EQ(got.size(), expected.size()) << "cut at " << size << ": " << result.stopped_because;
    ASSERT_TRUE(got == expected) << "cut at " << size;
    EXPECT_EQ(result.messages, expected.size());
    EXPECT_EQ(result.chunks, complete);
    EXPECT_EQ(result.corrupt_chunks, 0u);
    EXPECT_EQ(result.channels, 2u) << "the channels precede the first chunk";
    EXPECT_LE(result.bytes_dropped, size);
    if (size < summary_start) {
      EXPECT_NE(result.stopped_because.find("truncated at offset " + std::to_string(size)), std::string::npos)
          << result.stopped_because;
    } else {
      EXPECT_NE(result.stopped_because.find("the file was complete"), std::string::npos);
      EXPECT_EQ(result.bytes_dropped, 0u);
      EXPECT_EQ(complete, chunks.size());
    }
    // The repaired file is indexed and complete in itself.
    McapReader reader(fixed);
    EXPECT_TRUE(reader.has_summary());
    EXPECT_EQ(reader.statistics().message_count, expected.size());
    EXPECT_EQ(reader.channels().at(2).metadata.at("k"), "v");
  }
}

INSTANTIATE_TEST_SUITE_P(AllCompressions, RecoverTruncated,
                         ::testing::Values(Compression::none, Compression::lz4, Compression::zstd),
                         [](const auto& info) {
                           std::string name(compression_name(info.param));
                           return name.empty() ? std::string("none") : name;
                         });

TEST(Recover, KilledWriterLosesOnlyWhatItHadNotFlushed) {
  testing::ScratchDir dir("recover_kill");
  const std::string file = dir.file("killed.mcap");
  pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    WriterOptions options;
    options.compression = Compression::zstd;
    McapWriter writer(file, options);
    writer.add_channel(0, "a", "cdr");
    writer.add_channel(0, "b", "cdr");
    for (uint32_t i = 0; i < 37; ++i) {
      write(writer, make_message(i));
      if (i == 29) writer.flush();  // 0..29 flushed, 30..36 only in memory
    }
    ::kill(::getpid(), SIGKILL);
  }
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL);

  EXPECT_THROW(McapReader{file}, McapError);
  const std::string fixed = dir.file("fixed.mcap");
  RecoverResult result = recover(file, fixed);
  std::vector<OwnedMessage> got = testing::read_all(fixed);
  ASSERT_EQ(got.size(), 30u) << result.stopped_because;
  for (uint32_t i = 0; i < 30; ++i) EXPECT_TRUE(got[i] == make_message(i)) << i;
  EXPECT_EQ(result.stopped_because, "end of file");
  McapReader reader(fixed);
  EXPECT_EQ(reader.chunks().front().compression, "zstd");
}

TEST(Recover, SizeLimitedDiskLeavesTheFlushedMessagesRecoverable) {
  testing::ScratchDir dir("recover_full");
  const std::string file = dir.file("full.mcap");
  constexpr rlim_t kLimitBytes = 100 * 1024;
  pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    // A file-size limit: writes past it fail with EFBIG, like a disk that fills up.
    ::signal(SIGXFSZ, SIG_IGN);
    rlimit limit{kLimitBytes, kLimitBytes};
    ::setrlimit(RLIMIT_FSIZE, &limit);
    uint32_t flushed = 0;
    McapWriter writer(file, {});
    writer.add_channel(0, "a", "cdr");
    writer.add_channel(0, "b", "cdr");
    try {
      for (uint32_t i = 0; i < 1000; ++i) {
        write(writer, make_message(i));
        if ((i + 1) % kPerFlush == 0) {
          writer.flush();
          flushed = i + 1;
        }
      }
      std::_Exit(200);  // the limit never hit
    } catch (const McapError& e) {
      bool names_file = std::string(e.what()).rfind(file + ": write failed: ", 0) == 0;
      writer.close();  // must neither throw nor crash
      std::_Exit(names_file ? static_cast<int>(flushed / kPerFlush) : 201);
    }
  }
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status));
  const int flushed_chunks = WEXITSTATUS(status);
  ASSERT_GT(flushed_chunks, 5) << "the writer did not fail as expected (exit " << flushed_chunks << ")";
  ASSERT_LT(flushed_chunks, 20);

  RecoverResult result = recover(file, dir.file("fixed.mcap"));
  std::vector<OwnedMessage> got = testing::read_all(dir.file("fixed.mcap"));
  ASSERT_GE(got.size(), static_cast<size_t>(flushed_chunks) * kPerFlush) << result.stopped_because;
  for (uint32_t i = 0; i < got.size(); ++i) EXPECT_TRUE(got[i] == make_message(i)) << i;
}

TEST(Recover, CorruptChunkInTheMiddleIsSkippedAndTheRestKept) {
  testing::ScratchDir dir("recover_corrupt");
  const std::string whole = dir.file("whole.mcap");
  std::vector<OwnedMessage> written = write_flushed(whole, Compression::none, 30);
  std::vector<uint8_t> bytes = testing::read_bytes(whole);
  const ChunkInfo chunk = McapReader(whole).chunks().at(2);  // messages 10..14
  bytes[chunk.offset + chunk.length - 10] ^= 0xFF;
  const std::string bad = dir.file("bad.mcap");
  testing::write_bytes(bad, bytes);

  RecoverResult result = recover(bad, dir.file("fixed.mcap"));
  EXPECT_EQ(result.corrupt_chunks, 1u);
  EXPECT_EQ(result.chunks, 5u);
  EXPECT_EQ(result.bytes_dropped, chunk.length);
  EXPECT_EQ(result.metadata, 1u);
  std::vector<OwnedMessage> expected(written.begin(), written.begin() + 10);
  expected.insert(expected.end(), written.begin() + 15, written.end());
  EXPECT_TRUE(testing::read_all(dir.file("fixed.mcap")) == expected);
}

TEST(Recover, RefusesToOverwriteItsInput) {
  testing::ScratchDir dir("recover_self");
  const std::string file = dir.file("run.mcap");
  write_flushed(file, Compression::none, 5);
  EXPECT_THROW(recover(file, file), McapError);
  EXPECT_EQ(testing::read_all(file).size(), 5u);
}

}  // namespace
}  // namespace vpf::mcap
