// An installed robot PC: `cmake --install --component gateway` into a temporary prefix gives
// a gateway (no libtorch), its data (DDS profiles, gateway.yaml, the KUKA side) and the systemd
// unit; the installed gateway, with no source or build tree to lean on, answers the installed
// `vpf rsi-emulator` (the dry run of docs/gateway.md) and steps over DDS. DDS domain 159, RSI
// port 49659.
#include <gtest/gtest.h>

#include <csignal>
#include <cstdlib>
#include <filesystem>

#include "tests/integration/gateway_test_support.h"

namespace vpf::testing {
namespace {

namespace fs = std::filesystem;

TEST(Install, TheGatewayComponentRunsFromItsPrefix) {
  const fs::path prefix = fs::temp_directory_path() / ("vpf_install_" + std::to_string(getpid()));
  fs::remove_all(prefix);
  const std::string install = std::string(VPF_CMAKE_COMMAND) + " --install " + VPF_BUILD_DIR + " --prefix " +
                              prefix.string() + " --component gateway > " + (prefix.string() + ".log") + " 2>&1";
  ASSERT_EQ(std::system(install.c_str()), 0) << read_text(prefix.string() + ".log");
  for (const char* file :
       {"bin/vpf-gateway", "bin/vpf", "bin/vpf-rsi-emulator", "share/vpf/profiles/vpf_dds_profiles.xml",
        "share/vpf/config/gateway.yaml", "share/vpf/kuka/vpf_rsi.src", "share/vpf/security/make_dds_security.sh",
        "lib/systemd/system/vpf-gateway.service"})
    EXPECT_TRUE(fs::exists(prefix / file)) << file;
  EXPECT_FALSE(fs::exists(prefix / "bin/vpf-train")) << "the trainer belongs to the other component";
  const std::string listing = prefix.string() + ".ldd";
  ASSERT_EQ(std::system(("ldd " + (prefix / "bin/vpf-gateway").string() + " > " + listing).c_str()), 0);
  EXPECT_EQ(read_text(listing).find("libtorch"), std::string::npos) << read_text(listing);

  // The installed program with a config of its own (a local port, a camera picture).
  const std::string config = read_text((prefix / "share/vpf/config/gateway.yaml").string());
  const std::string yaml = gateway_temp_file("installed.yaml");
  std::ofstream(yaml) << "rsi:\n  listen_address: 127.0.0.1\n  port: 49659\ncamera:\n  source: " << write_camera_image()
                      << "\n  fps: 100\n";
  ASSERT_NE(config.find("env:"), std::string::npos) << "the shipped example is the documented one";
  ChildProcess gateway((prefix / "bin/vpf-gateway").string(), {"--config", yaml, "--domain", "159", "--quiet"});
  ASSERT_TRUE(gateway.wait_for_stderr(kRsiOpen, std::chrono::seconds(5))) << gateway.stderr_text();
  ChildProcess emulator((prefix / "bin/vpf-rsi-emulator").string(),
                        {"--port", "49659", "--start", "500,0,800,0,90,0", "--seconds", "60"});
  Participant trainer(test_dds(159));
  EnvDriver driver(trainer);
  ASSERT_TRUE(driver.wait_for_gateway(std::chrono::seconds(10)));
  driver.reset();
  Sample<msg::Observation> first, second;
  ASSERT_TRUE(driver.next_observation(first, std::chrono::seconds(5)));
  driver.act(first.data.key(), 0.01, 0.0);
  ASSERT_TRUE(driver.next_observation(second, std::chrono::seconds(5)));
  EXPECT_EQ(second.data.key().step(), 1u);
  emulator.signal(SIGINT);
  EXPECT_EQ(emulator.wait(std::chrono::seconds(10)), 0) << emulator.stderr_text() << emulator.stdout_text();
  EXPECT_NE(emulator.stdout_text().find("0 wrong IPOC"), std::string::npos) << emulator.stdout_text();
  const std::string report = emulator.stdout_text();
  const size_t at = report.find("TCP now X ");
  ASSERT_NE(at, std::string::npos) << report;
  // "..., N late, ...": a late reply's correction is never applied (RSI), at most 1 mm each
  // (0.25 m/s x 4 ms), so a loaded machine may leave the TCP that much short (26 seen in CI).
  const size_t late_at = report.rfind(" late", at);
  ASSERT_NE(late_at, std::string::npos) << report;
  const size_t late_from = report.rfind(' ', late_at - 1) + 1;
  const double tolerance_mm = 0.6 + 1.0 * std::stod(report.substr(late_from, late_at - late_from));
  EXPECT_NEAR(second.data.tcp().x_m() * 1e3, 510.0, tolerance_mm) << "10 mm along x, as asked";
  EXPECT_NEAR(std::stod(report.substr(at + 10)), 510.0, tolerance_mm) << report;
  gateway.signal(SIGTERM);
  EXPECT_EQ(gateway.wait(std::chrono::seconds(10)), 0) << gateway.stderr_text();
  fs::remove_all(prefix);
}

}  // namespace
}  // namespace vpf::testing
