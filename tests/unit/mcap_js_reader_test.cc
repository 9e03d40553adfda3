// An independent reader: files from McapWriter are opened with @mcap/core, the format's
// reference TypeScript library (tests/mcap_js/check_mcap.mjs: summary CRC, chunk CRCs,
// message indexes, counts). Needs node and npm; without them the test fails, saying so.
// The npm packages are installed once per build tree into <build>/mcap_js.
#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "recorder/mcap/mcap_recover.h"
#include "recorder/mcap/mcap_writer.h"
#include "recorder/mcap/testing/mcap_js_checker.h"
#include "recorder/mcap/testing/mcap_test_files.h"

namespace vpf::mcap {
namespace {

namespace fs = std::filesystem;

// A recording like vpf's: image-like observations plus small actions, two schemas,
// several chunks, metadata, and out-of-order log times (unsorted message indexes,
// overlapping chunks), which the checker must still return in log-time order.
void write_recording(const std::string& file, Compression compression) {
  WriterOptions options;
  options.compression = compression;
  options.chunk_size_bytes = 256 * 1024;
  McapWriter writer(file, options);
  uint16_t obs_schema = writer.add_schema("vpf::Observation", "omgidl", "struct Observation {};");
  uint16_t act_schema = writer.add_schema("vpf::Action", "omgidl", "struct Action {};");
  uint16_t obs = writer.add_channel(obs_schema, "vpf/observation", "cdr");
  uint16_t act = writer.add_channel(act_schema, "vpf/action", "cdr", {{"qos", "stream"}});
  uint16_t status = writer.add_channel(0, "vpf/trainer_status", "cdr");
  writer.write_metadata("run", {{"seed", "7"}});
  for (uint32_t i = 0; i < 300; ++i) {
    std::vector<uint8_t> image = testing::image_like_payload(i);
    uint64_t t = 1'700'000'000'000'000'000ull + 32'000'000ull * i;
    uint64_t late = i % 7 == 6 ? 40'000'000 : 0;  // logged before the previous frame
    writer.write_message(obs, i, t - late, t - late - 1000, image.data(), image.size());
    std::vector<uint8_t> action = testing::payload(i, 40);
    writer.write_message(act, i, t + (i % 10 == 3 ? 0 : 500), t, action.data(), action.size());
    if (i % 50 == 0) writer.write_message(status, i / 50, t - 5, t, nullptr, 0);
    if (i % 97 == 0) writer.flush();
  }
  writer.close();
}

TEST(McapJsReader, ReferenceTypeScriptReaderReadsEveryCompression) {
  const std::string checker = prepare_checker();
  ASSERT_FALSE(checker.empty());
  testing::ScratchDir dir("js");
  for (Compression c : {Compression::none, Compression::lz4, Compression::zstd}) {
    std::string name(compression_name(c));
    const std::string file = dir.file("run_" + (name.empty() ? std::string("none") : name) + ".mcap");
    write_recording(file, c);
    Shell check = run("node '" + checker + "' '" + file +
                      "' --expect-messages 606 --expect-channels 3 --expect-schemas 2 --no-decode");
    EXPECT_EQ(check.exit_code, 0) << check.output;
    std::printf("%s", check.output.c_str());
  }
}

TEST(McapJsReader, CheckerRejectsWrongCountsAndCorruptChunks) {
  const std::string checker = prepare_checker();
  ASSERT_FALSE(checker.empty());
  testing::ScratchDir dir("js_bad");
  const std::string file = dir.file("run.mcap");
  write_recording(file, Compression::none);
  Shell wrong = run("node '" + checker + "' '" + file + "' --expect-messages 605 --no-decode");
  EXPECT_EQ(wrong.exit_code, 1) << wrong.output;

  // One flipped byte inside the first chunk's records: the chunk CRC must catch it.
  std::vector<uint8_t> bytes = testing::read_bytes(file);
  McapReader reader(file);
  const ChunkInfo& chunk = reader.chunks().front();
  bytes[chunk.offset + chunk.length - 100] ^= 0x40;
  const std::string corrupt = dir.file("corrupt.mcap");
  testing::write_bytes(corrupt, bytes);
  Shell bad = run("node '" + checker + "' '" + corrupt + "' --no-decode");
  EXPECT_NE(bad.exit_code, 0) << bad.output;
  EXPECT_NE(bad.output.find("CRC"), std::string::npos) << bad.output;
}

TEST(McapJsReader, RecoveredFileIsValidForTheReferenceReader) {
  const std::string checker = prepare_checker();
  ASSERT_FALSE(checker.empty());
  testing::ScratchDir dir("js_recover");
  const std::string file = dir.file("run.mcap");
  write_recording(file, Compression::zstd);
  std::vector<uint8_t> bytes = testing::read_bytes(file);
  const std::string cut = dir.file("cut.mcap");
  testing::write_bytes(cut, bytes.data(), bytes.size() * 3 / 5);  // killed mid-recording
  const std::string fixed = dir.file("fixed.mcap");
  RecoverResult result = recover(cut, fixed);
  ASSERT_GT(result.messages, 100u);
  Shell check = run("node '" + checker + "' '" + fixed + "' --expect-messages " + std::to_string(result.messages) +
                    " --expect-channels 3 --expect-schemas 2 --no-decode");
  EXPECT_EQ(check.exit_code, 0) << check.output;
}

}  // namespace
}  // namespace vpf::mcap
