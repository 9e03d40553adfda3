// The RSI message core: tolerant parsing of <Rob>, refusal of every malformed kind, the
// exact <Sen> reply text, and a fuzz loop.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "robot_gateway/rsi/rsi_datagrams.h"
#include "robot_gateway/rsi/rsi_message.h"

namespace vpf::gateway {
namespace {

// As KSS 8 sends it, with the extra elements a real configuration often carries.
const char* kKukaFrame =
    "<Rob Type=\"KUKA\">\n"
    "  <RIst X=\"445.5\" Y=\"-12.25\" Z=\"890.0\" A=\"180.0\" B=\"0.5\" C=\"179.9\"/>\n"
    "  <RSol X=\"445.6\" Y=\"-12.0\" Z=\"890.0\" A=\"180.0\" B=\"0.5\" C=\"179.9\"/>\n"
    "  <AIPos A1=\"1.0\" A2=\"-90.0\" A3=\"90.0\" A4=\"0.0\" A5=\"45.0\" A6=\"0.0\"/>\n"
    "  <ASPos A1=\"1.1\" A2=\"-90.0\" A3=\"90.0\" A4=\"0.0\" A5=\"45.0\" A6=\"0.0\"/>\n"
    "  <ETemp>25.0</ETemp>\n"
    "  <MACur A1=\"0.1\" A2=\"2.5\" A3=\"1.5\" A4=\"0.0\" A5=\"0.2\" A6=\"0.0\"/>\n"
    "  <Delay D=\"3\"/>\n"
    "  <Digout o1=\"0\" o2=\"1\"/>\n"
    "  <IPOC>0004208163</IPOC>\n"
    "</Rob>";

TEST(RsiParse, ReadsTheKukaFormat) {
  const ParseResult r = parse_robot_frame(kKukaFrame);
  ASSERT_TRUE(r.ok()) << r.message;
  const RobotFrame& f = r.frame;
  EXPECT_EQ(f.ipoc, 4208163u);
  EXPECT_EQ(f.ipoc_text, "0004208163");  // leading zeros kept for the echo
  EXPECT_EQ(f.actual, (CartesianPose{445.5, -12.25, 890.0, 180.0, 0.5, 179.9}));
  ASSERT_TRUE(f.setpoint.has_value());
  EXPECT_DOUBLE_EQ(f.setpoint->x_mm, 445.6);
  ASSERT_TRUE(f.axis_actual_deg && f.axis_setpoint_deg && f.motor_current);
  EXPECT_DOUBLE_EQ((*f.axis_actual_deg)[1], -90.0);
  EXPECT_DOUBLE_EQ((*f.axis_setpoint_deg)[0], 1.1);
  EXPECT_DOUBLE_EQ((*f.motor_current)[1], 2.5);
  EXPECT_EQ(f.delay, 3);
}

TEST(RsiParse, ToleratesCaseWhitespaceQuotesOrderAndExtras) {
  const ParseResult r = parse_robot_frame(
      "<?xml version=\"1.0\"?>\r\n<!-- hi --><rob type='KUKA' extra=\"1\">"
      "<rist  c = '3' b='2' a=\"1\"\tz='30' y=\"20\" x='+10' unknown='q' />"
      "<Unknown><Nested RIst='x'/>text</Unknown>"
      "<ipoc>\n 77 \n</ipoc></ROB>\n");
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_EQ(r.frame.actual, (CartesianPose{10, 20, 30, 1, 2, 3}));
  EXPECT_EQ(r.frame.ipoc, 77u);
  EXPECT_EQ(r.frame.ipoc_text, "77");
  EXPECT_FALSE(r.frame.setpoint || r.frame.axis_actual_deg || r.frame.motor_current || r.frame.delay);
}

TEST(RsiParse, IdenticalRepeatsAreAccepted) {
  EXPECT_TRUE(
      parse_robot_frame("<Rob><RIst X='1' X='1' Y='0' Z='0' A='0' B='0' C='0'/><IPOC>5</IPOC><IPOC>5</IPOC></Rob>")
          .ok());
}

struct Bad {
  const char* name;
  std::string datagram;
  ParseError expected;
};

TEST(RsiParse, RefusesEveryMalformedKind) {
  const std::string ok_rist = "<RIst X='1' Y='2' Z='3' A='4' B='5' C='6'/>";
  const std::string good = "<Rob Type='KUKA'>" + ok_rist + "<IPOC>9</IPOC></Rob>";
  ASSERT_TRUE(parse_robot_frame(good).ok());
  const std::vector<Bad> cases = {
      {"empty", "", ParseError::kEmpty},
      {"over 8 KB", "<Rob>" + ok_rist + "<P>" + std::string(9000, 'x') + "</P><IPOC>9</IPOC></Rob>",
       ParseError::kTooLarge},
      {"truncated", good.substr(0, good.size() - 3), ParseError::kMalformed},
      {"truncated in a tag", good.substr(0, 20), ParseError::kMalformed},
      {"unclosed quote", "<Rob><RIst X='1/><IPOC>9</IPOC></Rob>", ParseError::kMalformed},
      {"mismatched end", "<Rob>" + ok_rist + "<IPOC>9</IPOX></Rob>", ParseError::kMalformed},
      {"trailing bytes", good + "x", ParseError::kMalformed},
      {"two roots", good + good, ParseError::kMalformed},
      {"missing IPOC", "<Rob>" + ok_rist + "</Rob>", ParseError::kMissingIpoc},
      {"IPOC not a number", "<Rob>" + ok_rist + "<IPOC>12a</IPOC></Rob>", ParseError::kBadIpoc},
      {"IPOC negative", "<Rob>" + ok_rist + "<IPOC>-1</IPOC></Rob>", ParseError::kBadIpoc},
      {"IPOC overflow", "<Rob>" + ok_rist + "<IPOC>99999999999999999999</IPOC></Rob>", ParseError::kBadIpoc},
      {"IPOC empty", "<Rob>" + ok_rist + "<IPOC></IPOC></Rob>", ParseError::kBadIpoc},
      {"duplicate IPOC", "<Rob>" + ok_rist + "<IPOC>9</IPOC><IPOC>10</IPOC></Rob>", ParseError::kDuplicateConflict},
      {"NaN", "<Rob><RIst X='NaN' Y='2' Z='3' A='4' B='5' C='6'/><IPOC>9</IPOC></Rob>", ParseError::kBadNumber},
      {"nan lower", "<Rob><RIst X='nan' Y='2' Z='3' A='4' B='5' C='6'/><IPOC>9</IPOC></Rob>", ParseError::kBadNumber},
      {"inf", "<Rob><RIst X='1' Y='inf' Z='3' A='4' B='5' C='6'/><IPOC>9</IPOC></Rob>", ParseError::kBadNumber},
      {"overflowing double", "<Rob><RIst X='1e999' Y='2' Z='3' A='4' B='5' C='6'/><IPOC>9</IPOC></Rob>",
       ParseError::kBadNumber},
      {"non-numeric", "<Rob><RIst X='1' Y='2' Z='abc' A='4' B='5' C='6'/><IPOC>9</IPOC></Rob>", ParseError::kBadNumber},
      {"number with junk", "<Rob><RIst X='1.0mm' Y='2' Z='3' A='4' B='5' C='6'/><IPOC>9</IPOC></Rob>",
       ParseError::kBadNumber},
      {"hex", "<Rob><RIst X='0x10' Y='2' Z='3' A='4' B='5' C='6'/><IPOC>9</IPOC></Rob>", ParseError::kBadNumber},
      {"bad delay", "<Rob>" + ok_rist + "<Delay D='1.5'/><IPOC>9</IPOC></Rob>", ParseError::kBadNumber},
      {"wrong root", "<Sen Type='ImFree'>" + ok_rist + "<IPOC>9</IPOC></Sen>", ParseError::kWrongRoot},
      {"no RIst", "<Rob><IPOC>9</IPOC></Rob>", ParseError::kMissingField},
      {"RIst lacks C", "<Rob><RIst X='1' Y='2' Z='3' A='4' B='5'/><IPOC>9</IPOC></Rob>", ParseError::kMissingField},
      {"duplicate attribute", "<Rob><RIst X='1' x='2' Y='2' Z='3' A='4' B='5' C='6'/><IPOC>9</IPOC></Rob>",
       ParseError::kDuplicateConflict},
      {"duplicate RIst", "<Rob>" + ok_rist + "<RIst X='9' Y='2' Z='3' A='4' B='5' C='6'/><IPOC>9</IPOC></Rob>",
       ParseError::kDuplicateConflict},
      {"too deep",
       "<Rob>" + ok_rist + "<a><b><c><d><e><f><g><h><i/></h></g></f></e></d></c></b></a><IPOC>9</IPOC></Rob>",
       ParseError::kTooDeep},
      {"doctype", "<!DOCTYPE x><Rob>" + ok_rist + "<IPOC>9</IPOC></Rob>", ParseError::kMalformed},
      {"random bytes", std::string("\x01\xff<\x80=\"\0\0", 8), ParseError::kMalformed},
  };
  for (const Bad& b : cases) {
    const ParseResult r = parse_robot_frame(b.datagram);
    EXPECT_EQ(r.error, b.expected) << b.name << ": got " << to_string(r.error);
    EXPECT_FALSE(r.message.empty()) << b.name;
  }
}

TEST(RsiParse, TenThousandMutatedDatagramsNeverCrashOrAcceptNonFinite) {
  std::mt19937_64 rng(42);
  RobotFrame base;
  base.ipoc = 123456;
  base.actual = {445, 0, 890, 180, 0, 180};
  base.axis_actual_deg = std::array<double, 6>{1, 2, 3, 4, 5, 6};
  base.motor_current = std::array<double, 6>{0.1, 0.2, 0.3, 0.4, 0.5, 0.6};
  std::string valid;
  format_robot_datagram(base, valid);
  ASSERT_TRUE(parse_robot_frame(valid).ok());
  const std::string alphabet = "<>/='\" \tabcXYZRobIPOCnaif0123456789.-+e&!?";
  int accepted = 0;
  RobotFrame out;
  for (int i = 0; i < 10000; ++i) {
    std::string d;
    switch (i % 4) {
      case 0:
        d = make_fuzz_datagram(static_cast<FuzzKind>(i % kFuzzKindCount), valid, rng);
        break;
      case 1: {  // flip a few bytes
        d = valid;
        for (int k = 0; k < 1 + i % 5; ++k) d[rng() % d.size()] = static_cast<char>(rng() % 256);
        break;
      }
      case 2: {  // splice in characters that matter to the grammar
        d = valid;
        for (int k = 0; k < 1 + i % 4; ++k) d.insert(rng() % d.size(), 1, alphabet[rng() % alphabet.size()]);
        break;
      }
      default: {  // delete a range
        d = valid;
        const std::size_t at = rng() % d.size();
        d.erase(at, 1 + rng() % 40);
      }
    }
    // A copy of exactly the datagram's size, so a read past it would show under ASan.
    const std::unique_ptr<char[]> exact(new char[d.size() + 1]);
    std::copy(d.begin(), d.end(), exact.get());
    if (parse_robot_frame(std::string_view(exact.get(), d.size()), out) == ParseError::kNone) {
      ++accepted;
      const CartesianPose& p = out.actual;
      for (double v : {p.x_mm, p.y_mm, p.z_mm, p.a_deg, p.b_deg, p.c_deg}) ASSERT_TRUE(std::isfinite(v)) << d;
      ASSERT_FALSE(out.ipoc_text.empty());
    }
  }
  EXPECT_LT(accepted, 10000);  // some mutations are harmless (a digit changed); most are not
}

TEST(RsiReply, ExactTextAndVerbatimIpoc) {
  Correction c;
  c.x_mm = 0.5;
  c.y_mm = -0.123456;
  c.z_mm = -0.00001;  // rounds to zero: written without a sign
  EXPECT_EQ(format_sensor_reply(c, "0004208163", "ImFree"),
            "<Sen Type=\"ImFree\"><RKorr X=\"0.5000\" Y=\"-0.1235\" Z=\"0.0000\" A=\"0.0000\" B=\"0.0000\" "
            "C=\"0.0000\"/><IPOC>0004208163</IPOC></Sen>");
}

TEST(RsiReply, BufferFormRefusesWhatItCannotWriteSafely) {
  char buf[kMaxReplyBytes];
  const Correction zero;
  const std::size_t n = format_sensor_reply(zero, "42", "ImFree", buf, sizeof buf);
  ASSERT_GT(n, 0u);
  EXPECT_EQ(format_sensor_reply(zero, "42", "ImFree", buf, n - 1), 0u);  // too small
  EXPECT_EQ(format_sensor_reply(zero, "", "ImFree", buf, sizeof buf), 0u);
  EXPECT_EQ(format_sensor_reply(zero, "4<2", "ImFree", buf, sizeof buf), 0u);
  EXPECT_EQ(format_sensor_reply(zero, " 42", "ImFree", buf, sizeof buf), 0u);
  EXPECT_EQ(format_sensor_reply(zero, "42", "Im\"Free", buf, sizeof buf), 0u);
  Correction nan;
  nan.x_mm = std::nan("");
  EXPECT_EQ(format_sensor_reply(nan, "42", "ImFree", buf, sizeof buf), 0u);
}

TEST(RsiReply, RoundTripsThroughTheControllerSideParser) {
  Correction c;
  c.x_mm = 1.25;
  c.y_mm = -0.75;
  SensorReply back;
  ASSERT_EQ(parse_sensor_reply(format_sensor_reply(c, "77", "ImFree"), back), ParseError::kNone);
  EXPECT_EQ(back.ipoc, 77u);
  EXPECT_EQ(back.ipoc_text, "77");
  EXPECT_DOUBLE_EQ(back.correction.x_mm, 1.25);
  EXPECT_DOUBLE_EQ(back.correction.y_mm, -0.75);
  EXPECT_EQ(parse_sensor_reply("<Rob><IPOC>1</IPOC></Rob>", back), ParseError::kWrongRoot);
  EXPECT_EQ(parse_sensor_reply("<Sen><RKorr X='1'/></Sen>", back), ParseError::kMissingIpoc);
}

}  // namespace
}  // namespace vpf::gateway
