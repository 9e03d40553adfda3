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
#include "recorder/mcap/testing/mcap_test_files.h"

namespace vpf::mcap {
namespace {

namespace fs = std::filesystem;

struct Shell {
  int exit_code;
  std::string output;
};

Shell run(const std::string& command) {
  Shell r{-1, {}};
  std::FILE* pipe = ::popen((command + " 2>&1").c_str(), "r");
  if (pipe == nullptr) return r;
  char buffer[4096];
  size_t n;
  while ((n = std::fread(buffer, 1, sizeof(buffer), pipe)) > 0) r.output.append(buffer, n);
  int status = ::pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

std::string slurp(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// <build>/mcap_js: beside bin/, where CMake puts the test executables.
fs::path js_dir() {
  fs::path exe_dir = fs::read_symlink("/proc/self/exe").parent_path();
  fs::path build = exe_dir.filename() == "bin" ? exe_dir.parent_path() : exe_dir;
  return build / "mcap_js";
}

// Copies tests/mcap_js into the build tree and runs `npm install` there, once: a lock file
// serialises parallel test processes, a marker holding the lock file's text skips reinstalls.
std::string prepare_checker() {
  const fs::path source = fs::path(VPF_SOURCE_DIR) / "tests" / "mcap_js";
  const fs::path dir = js_dir();
  fs::create_directories(dir);
  Shell node = run("node --version");
  Shell npm = run("npm --version");
  if (node.exit_code != 0 || npm.exit_code != 0) {
    ADD_FAILURE() << "node and npm are needed for the independent MCAP check (Debian: "
                     "apt-get install nodejs npm); node said: "
                  << node.output << " npm said: " << npm.output;
    return {};
  }
  int lock = ::open((dir.string() + ".lock").c_str(), O_CREAT | O_RDWR | O_CLOEXEC, 0644);
  EXPECT_GE(lock, 0);
  ::flock(lock, LOCK_EX);
  for (const char* name : {"package.json", "package-lock.json", "check_mcap.mjs"}) {
    fs::copy_file(source / name, dir / name, fs::copy_options::overwrite_existing);
  }
  const std::string wanted = slurp(source / "package-lock.json");
  const fs::path marker = dir / "installed.marker";
  std::string failure;
  if (!fs::exists(dir / "node_modules") || slurp(marker) != wanted) {
    Shell install = run("npm install --prefix '" + dir.string() + "' --no-audit --no-fund");
    if (install.exit_code == 0) {
      std::ofstream(marker, std::ios::binary) << wanted;
    } else {
      failure = "npm install in " + dir.string() + " failed:\n" + install.output;
    }
  }
  ::flock(lock, LOCK_UN);
  ::close(lock);
  if (!failure.empty()) {
    ADD_FAILURE() << failure;
    return {};
  }
  return (dir / "check_mcap.mjs").string();
}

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
                    "' --expect-messages 606 --expect-channels 3 --expect-schemas 2");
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
  Shell wrong = run("node '" + checker + "' '" + file + "' --expect-messages 605");
  EXPECT_EQ(wrong.exit_code, 1) << wrong.output;

  // One flipped byte inside the first chunk's records: the chunk CRC must catch it.
  std::vector<uint8_t> bytes = testing::read_bytes(file);
  McapReader reader(file);
  const ChunkInfo& chunk = reader.chunks().front();
  bytes[chunk.offset + chunk.length - 100] ^= 0x40;
  const std::string corrupt = dir.file("corrupt.mcap");
  testing::write_bytes(corrupt, bytes);
  Shell bad = run("node '" + checker + "' '" + corrupt + "'");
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
  Shell check = run("node '" + checker + "' '" + fixed + "' --expect-messages " +
                    std::to_string(result.messages) + " --expect-channels 3 --expect-schemas 2");
  EXPECT_EQ(check.exit_code, 0) << check.output;
}

}  // namespace
}  // namespace vpf::mcap
