// Bad input and failing output: every error is an McapError that names the file (and the
// offset where one applies); a full disk never crashes the writer or throws twice.
#include <gtest/gtest.h>

#include <string>

#include "recorder/mcap/mcap_reader.h"
#include "recorder/mcap/mcap_recover.h"
#include "recorder/mcap/mcap_writer.h"
#include "recorder/mcap/testing/mcap_test_files.h"

namespace vpf::mcap {
namespace {

// The McapError message of opening `file` and reading all of it ("" if none).
std::string read_error(const std::string& file) {
  try {
    McapReader reader(file);
    reader.for_each_message([](const Message&) {});
  } catch (const McapError& e) {
    return e.what();
  }
  return "";
}

std::string small_recording(const std::string& file, Compression compression) {
  WriterOptions options;
  options.compression = compression;
  options.chunk_size_bytes = 16 * 1024;
  McapWriter writer(file, options);
  uint16_t ch = writer.add_channel(writer.add_schema("S", "omgidl", "struct S {};"), "t", "cdr");
  for (uint32_t i = 0; i < 40; ++i) {
    std::vector<uint8_t> data = testing::image_like_payload(i, 2000);
    writer.write_message(ch, i, i, i, data.data(), data.size());
  }
  writer.close();
  return file;
}

TEST(McapErrors, ZeroByteFile) {
  testing::ScratchDir dir("zero");
  const std::string file = dir.file("zero.mcap");
  testing::write_bytes(file, nullptr, 0);
  EXPECT_EQ(read_error(file), file + ": empty file (0 bytes), not an MCAP file");
  EXPECT_THROW(recover(file, dir.file("fixed.mcap")), McapError);
}

TEST(McapErrors, RandomBytesAndTextAreNotMcap) {
  testing::ScratchDir dir("random");
  const std::string random = dir.file("random.mcap");
  testing::write_bytes(random, testing::payload(1, 5000));
  EXPECT_EQ(read_error(random), random + ": not an MCAP file (bad magic at offset 0)");
  const std::string text = dir.file("notes.txt");
  std::string words = "x_m,y_m\n0.1,0.2\n";
  testing::write_bytes(text, reinterpret_cast<const uint8_t*>(words.data()), words.size());
  EXPECT_EQ(read_error(text), text + ": not an MCAP file (bad magic at offset 0)");
  try {
    recover(text, dir.file("fixed.mcap"));
    ADD_FAILURE() << "recover accepted a text file";
  } catch (const McapError& e) {
    EXPECT_EQ(std::string(e.what()), text + ": not an MCAP file (bad magic at offset 0)");
  }
}

TEST(McapErrors, MissingFileAndDirectory) {
  testing::ScratchDir dir("missing");
  EXPECT_EQ(read_error(dir.file("nope.mcap")), dir.file("nope.mcap") + ": cannot open: No such file or directory");
  EXPECT_NE(read_error(dir.file("")).find("is a directory"), std::string::npos);
  try {
    McapWriter writer(dir.file("no/such/dir/out.mcap"), {});
    ADD_FAILURE() << "opened a file in a missing directory";
  } catch (const McapError& e) {
    EXPECT_EQ(std::string(e.what()),
              dir.file("no/such/dir/out.mcap") + ": cannot open for writing: No such file or directory");
  }
}

TEST(McapErrors, TruncatedFileIsRefusedWithItsNameAtEveryLength) {
  testing::ScratchDir dir("truncated");
  const std::string whole = small_recording(dir.file("whole.mcap"), Compression::zstd);
  std::vector<uint8_t> bytes = testing::read_bytes(whole);
  const std::string cut = dir.file("cut.mcap");
  for (size_t size = 1; size < bytes.size(); size += size < 64 ? 1 : 997) {
    testing::write_bytes(cut, bytes.data(), size);
    std::string error = read_error(cut);
    ASSERT_EQ(error.rfind(cut + ": ", 0), 0u) << "at " << size << " bytes: '" << error << "'";
    if (size >= 40) {
      EXPECT_NE(error.find("cut short"), std::string::npos) << error;
    }
  }
  testing::write_bytes(cut, bytes.data(), bytes.size() - 1);
  EXPECT_EQ(read_error(cut), cut + ": incomplete: no closing magic at offset " + std::to_string(bytes.size() - 9) +
                                 " (the recording was cut short; recover() can repair it)");
}

TEST(McapErrors, ChunkCrcMismatchIsDetected) {
  testing::ScratchDir dir("crc");
  for (Compression c : {Compression::none, Compression::zstd, Compression::lz4}) {
    const std::string file = small_recording(dir.file("run.mcap"), c);
    std::vector<uint8_t> bytes = testing::read_bytes(file);
    const ChunkInfo chunk = McapReader(file).chunks().at(1);
    bytes[chunk.offset + chunk.length - chunk.compressed_size / 2] ^= 0x01;
    const std::string bad = dir.file("bad.mcap");
    testing::write_bytes(bad, bytes);
    std::string error = read_error(bad);
    EXPECT_EQ(error.rfind(bad + ": ", 0), 0u) << error;
    if (c == Compression::none) {
      EXPECT_NE(error.find("CRC mismatch in Chunk record at offset " + std::to_string(chunk.offset)), std::string::npos)
          << error;
    } else {  // a flipped compressed byte breaks decompression or the CRC
      EXPECT_TRUE(error.find("CRC mismatch") != std::string::npos ||
                  error.find("cannot decompress") != std::string::npos)
          << error;
    }
  }
}

TEST(McapErrors, SummaryCrcMismatchIsDetected) {
  testing::ScratchDir dir("summary_crc");
  const std::string file = small_recording(dir.file("run.mcap"), Compression::none);
  std::vector<uint8_t> bytes = testing::read_bytes(file);
  bytes[bytes.size() - 60] ^= 0x10;  // inside the summary offsets
  const std::string bad = dir.file("bad.mcap");
  testing::write_bytes(bad, bytes);
  EXPECT_NE(read_error(bad).find(bad + ": summary CRC mismatch"), std::string::npos) << read_error(bad);
}

TEST(McapErrors, RandomCorruptionIsAnErrorNeverACrash) {
  testing::ScratchDir dir("fuzz");
  std::mt19937_64 rng(20261214);
  for (Compression c : {Compression::none, Compression::zstd, Compression::lz4}) {
    const std::vector<uint8_t> good = testing::read_bytes(small_recording(dir.file("good.mcap"), c));
    const std::string bad = dir.file("bad.mcap");
    for (int trial = 0; trial < 150; ++trial) {
      std::vector<uint8_t> bytes = good;
      // Flip a few bytes anywhere, or only in the summary and footer.
      size_t from = trial % 3 == 0 ? bytes.size() - 400 : 0;
      for (int flips = 1 + static_cast<int>(rng() % 6); flips > 0; --flips) {
        bytes[from + rng() % (bytes.size() - from)] ^= static_cast<uint8_t>(1 + rng() % 255);
      }
      testing::write_bytes(bad, bytes);
      try {
        McapReader reader(bad);
        reader.for_each_message([](const Message&) {});
        reader.metadata();
        reader.statistics();
      } catch (const McapError& e) {
        ASSERT_EQ(std::string(e.what()).rfind(bad + ": ", 0), 0u) << e.what();
      }
      try {
        recover(bad, dir.file("fixed.mcap"));
      } catch (const McapError& e) {
        ASSERT_EQ(std::string(e.what()).rfind(bad + ": ", 0), 0u) << e.what();
        continue;
      }
      EXPECT_NO_THROW(testing::read_all(dir.file("fixed.mcap"))) << "trial " << trial;
    }
  }
}

TEST(McapErrors, FullDiskThrowsNamingTheFileAndNeverTwice) {
  // Writes to /dev/full fail with ENOSPC, as on a full disk.
  WriterOptions options;
  options.chunk_size_bytes = 64 * 1024;
  McapWriter writer("/dev/full", options);
  uint16_t ch = writer.add_channel(0, "vpf/observation", "cdr");
  std::vector<uint8_t> image = testing::image_like_payload(0);
  std::string error;
  try {
    for (uint32_t i = 0; i < 1000; ++i) writer.write_message(ch, i, i, i, image.data(), image.size());
    writer.flush();
  } catch (const McapError& e) {
    error = e.what();
  }
  EXPECT_EQ(error, "/dev/full: write failed: No space left on device");
  // Later writes say so again; close() is a quiet no-op, twice.
  EXPECT_THROW(writer.write_message(ch, 0, 0, 0, image.data(), image.size()), McapError);
  EXPECT_THROW(writer.flush(), McapError);
  EXPECT_NO_THROW(writer.close());
  EXPECT_NO_THROW(writer.close());
}

TEST(McapErrors, FullDiskOnCloseThrowsOnce) {
  McapWriter writer("/dev/full", {});
  writer.add_channel(0, "t", "cdr");  // small records stay in the stdio buffer until close
  try {
    writer.close();
    ADD_FAILURE() << "close() on /dev/full succeeded";
  } catch (const McapError& e) {
    EXPECT_EQ(std::string(e.what()), "/dev/full: write failed: No space left on device");
  }
  EXPECT_NO_THROW(writer.close());
}

TEST(McapErrors, WriterMisuseIsReported) {
  testing::ScratchDir dir("misuse");
  McapWriter writer(dir.file("w.mcap"), {});
  uint8_t byte = 0;
  EXPECT_THROW(writer.write_message(9, 0, 0, 0, &byte, 1), McapError);
  EXPECT_THROW(writer.add_channel(5, "t", "cdr"), McapError);
  writer.close();
  EXPECT_THROW(writer.add_channel(0, "t", "cdr"), McapError);
}

}  // namespace
}  // namespace vpf::mcap
