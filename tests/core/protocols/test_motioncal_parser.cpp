// MotionCal / Adafruit AHRS lines on recorded-style byte strings: scaling of every variant, the
// Raw/Uni preference, calibration echoes, and every reject reason counted exactly.
#include <gtest/gtest.h>

#include <cmath>

#include "protocol_test_util.h"
#include "protocols/motioncal_parser.h"

namespace lodestone {
namespace {

using test::expect_vec_near;
using test::feed_whole;

const test::ParserFactory kMotionCal = test::factory<MotionCalParser>(MotionCalOptions{});

constexpr double kDeg = 3.14159265358979323846 / 180.0;

// What Adafruit_AHRS calibration.ino prints for one reading (Serial.println: CRLF), preceded by a
// start-up banner and the echo it prints after receiving a calibration.
const std::string kCalibrationIno =
    "Calibration filesys test\r\n"
    "Raw:100,-284,8200,9,-18,4,-284,176,-398\r\n"
    "Uni:0.12,-0.34,9.81,0.0100,-0.0200,0.0050,-28.40,17.60,-39.80\r\n"
    "Raw:102,-280,8199,8,-17,5,-283,177,-399\r\n"
    "Uni:0.13,-0.33,9.80,0.0090,-0.0190,0.0060,-28.30,17.70,-39.90\r\n"
    "Cal1:0.000,0.000,0.000,0.000,0.000,0.000,12.500,-7.250,30.750,47.500\r\n"
    "Cal2:1.020,0.015,-0.020,0.015,0.980,0.005,-0.020,0.005,1.010\r\n";

TEST(MotionCalParser, DecodesIntegerRawCountsWithTheSketchScaling) {
  MotionCalOptions o;
  o.sample_lines = MotionCalSampleLines::RawOnly;
  const auto r = feed_whole(test::factory<MotionCalParser>(o), "Raw:100,-284,8200,9,-18,4,-284,176,-398\r", 2.5);
  ASSERT_EQ(r.out.samples.size(), 1u);
  const RawSample& s = r.out.samples[0];
  EXPECT_EQ(s.t, 2.5);
  expect_vec_near(*s.accel, 100 * 9.8 / 8192, -284 * 9.8 / 8192, 8200 * 9.8 / 8192);
  expect_vec_near(*s.gyro, 9 / 16.0 * kDeg, -18 / 16.0 * kDeg, 4 / 16.0 * kDeg);
  expect_vec_near(s.mag, -28.4, 17.6, -39.8);
  EXPECT_EQ(r.stats.accepted, 1u);
  EXPECT_EQ(r.stats.total_rejected(), 0u);
}

TEST(MotionCalParser, AutoUsesRawUntilUniAppearsThenUniOnly) {
  const auto r = feed_whole(kMotionCal, kCalibrationIno);
  // Raw #1 (before any Uni), Uni #1, Uni #2; Raw #2 is ignored once Uni lines are known to come.
  ASSERT_EQ(r.out.samples.size(), 3u);
  expect_vec_near(r.out.samples[0].mag, -28.4, 17.6, -39.8);
  const RawSample& u = r.out.samples[1];
  EXPECT_DOUBLE_EQ(u.mag.x(), -28.40);
  EXPECT_DOUBLE_EQ(u.accel->z(), 9.81);
  EXPECT_DOUBLE_EQ(u.gyro->x(), 0.0100);  // Uni gyro is rad/s already
  EXPECT_DOUBLE_EQ(r.out.samples[2].mag.z(), -39.90);
  EXPECT_EQ(r.stats.accepted, 3u);
  EXPECT_EQ(r.stats.records, 2u);   // Cal1, Cal2
  EXPECT_EQ(r.stats.ignored, 1u);   // Raw #2
  EXPECT_EQ(r.stats.banner, 1u);    // "Calibration filesys test"
  EXPECT_EQ(r.stats.total_rejected(), 0u);
  test::expect_split_invariant(kMotionCal, kCalibrationIno);
}

TEST(MotionCalParser, DecodesCalibrationEchoes) {
  const auto r = feed_whole(kMotionCal, kCalibrationIno);
  ASSERT_EQ(r.out.calibration_echoes.size(), 2u);
  const CalibrationEcho& c1 = r.out.calibration_echoes[0];
  EXPECT_EQ(c1.kind, CalibrationEcho::Kind::Offsets);
  EXPECT_DOUBLE_EQ(c1.hard_iron_ut.y(), -7.25);
  EXPECT_DOUBLE_EQ(c1.field_ut, 47.5);
  const CalibrationEcho& c2 = r.out.calibration_echoes[1];
  EXPECT_EQ(c2.kind, CalibrationEcho::Kind::SoftIron);
  EXPECT_DOUBLE_EQ(c2.soft_iron(0, 0), 1.02);
  EXPECT_DOUBLE_EQ(c2.soft_iron(1, 2), 0.005);  // row-major
  EXPECT_DOUBLE_EQ(c2.soft_iron(2, 0), -0.02);
}

TEST(MotionCalParser, DecodesTheFloatRawVariantOfCalibratedOrientation) {
  // calibrated_orientation.ino: m/s^2, deg/s, uT, ", " separators; Orientation lines are ignored.
  const std::string text =
      "Raw: 0.1200, -0.3400, 9.8100, 0.5730, -1.1459, 0.2865, -28.4000, 17.6000, -39.8000\n"
      "Orientation: 181.25 -1.98 0.70\n";
  const auto r = feed_whole(kMotionCal, text);
  ASSERT_EQ(r.out.samples.size(), 1u);
  const RawSample& s = r.out.samples[0];
  EXPECT_DOUBLE_EQ(s.accel->y(), -0.34);
  EXPECT_NEAR(s.gyro->x(), 0.5730 * kDeg, 1e-15);
  EXPECT_DOUBLE_EQ(s.mag.z(), -39.8);
  EXPECT_EQ(r.stats.ignored, 1u);
  test::expect_split_invariant(kMotionCal, text);
}

TEST(MotionCalParser, ChecksInt16RangesExactly) {
  MotionCalOptions o;
  o.sample_lines = MotionCalSampleLines::RawOnly;
  const auto make = test::factory<MotionCalParser>(o);
  const auto r = feed_whole(make,
                            "Raw:32767,-32768,0,0,0,0,0,0,0\n"     // the extremes are fine
                            "Raw:32768,0,0,0,0,0,0,0,0\n"          // one past int16
                            "Raw:0,-32769,0,0,0,0,0,0,0\n"
                            "Raw:0,0,0,0,0,0,0,0,99999999999999999999\n");
  EXPECT_EQ(r.stats.accepted, 1u);
  EXPECT_EQ(r.stats.count(RejectReason::OutOfRange), 3u);
  EXPECT_EQ(r.stats.total_rejected(), 3u);
}

TEST(MotionCalParser, CountsEveryRejectReason) {
  const std::string text =
      "Raw:1,2,3,4,5,6,7,8,9\n"                               // ok (sample 1)
      "Raw:1,2,3,4,5,6,7,8\n"                                 // field_count
      "Raw:1,2,3,4,5,6,7,8,9,10\n"                            // field_count
      "Raw:1,2,3,4,x5,6,7,8,9\n"                              // bad_number
      "Raw:1,2,3,4,5,6,7,8,1.5\n"                             // bad_number (mixed variants)
      "Raw:1,2,3,4,5,6,7,,9\n"                                // bad_number (empty)
      "Uni:0.1,0.2,9.8,0,0,0,nan,17.6,-39.8\n"                 // nan_or_inf
      "Uni:0.1,0.2,9.8,0,0,0,inf,17.6,-39.8\n"                 // nan_or_inf
      "Uni:0.1,0.2,9.8,0,0,0,-28.4,17.6,ovf\n"                 // out_of_range (Arduino overflow)
      "Uni:0.1,0.2,9.8,0,0,0,-28.4,17.6,1e7\n"                 // out_of_range (absurd field)
      "Uni:0.1,0.2,9.8,0,0,0,-28.4,17.6,-39.8\n"               // ok (sample 2)
      "Cal1:1,2,3\n"                                          // field_count
      "Cal2:1,0,0,0,1,0,0,0,nan\n"                            // nan_or_inf
      "Hello\n"                                               // unknown_line (after a sample)
      "Ra\x01w:\xff\xfe\n"                                    // non_text_line
      + std::string(300, '7') + "\n"                          // overlong_line
      "Uni:0.1,0.2,9.8,0,0,0,-28.0,17.0,-39.0\n";             // ok (sample 3)
  const auto r = feed_whole(kMotionCal, text);
  EXPECT_EQ(r.stats.accepted, 3u);
  EXPECT_EQ(r.stats.count(RejectReason::FieldCount), 3u);
  EXPECT_EQ(r.stats.count(RejectReason::BadNumber), 3u);
  EXPECT_EQ(r.stats.count(RejectReason::NanOrInf), 3u);
  EXPECT_EQ(r.stats.count(RejectReason::OutOfRange), 2u);
  EXPECT_EQ(r.stats.count(RejectReason::UnknownLine), 1u);
  EXPECT_EQ(r.stats.count(RejectReason::NonTextLine), 1u);
  EXPECT_EQ(r.stats.count(RejectReason::OverlongLine), 1u);
  EXPECT_EQ(r.stats.total_rejected(), 14u);
  EXPECT_DOUBLE_EQ(r.out.samples[2].mag.z(), -39.0);  // resynced after the overlong line
  test::expect_split_invariant(kMotionCal, text);
}

TEST(MotionCalParser, TreatsGarbageBetweenLinesAsNonTextAndRecovers) {
  // A burst of line noise while plugging in, then clean lines.
  const std::string text = test::bytes({0x00, 0xF0, 0x13, 0x88, '\r'}) + "Raw:1,2,3,4,5,6,7,8,9\r\n";
  const auto r = feed_whole(kMotionCal, text);
  EXPECT_EQ(r.stats.accepted, 1u);
  EXPECT_EQ(r.stats.count(RejectReason::NonTextLine), 1u);
  test::expect_split_invariant(kMotionCal, text);
}

TEST(MotionCalParser, BannerLinesAreIgnoredOnlyBeforeTheFirstSampleAndOnlyAFew) {
  std::string text;
  for (int i = 0; i < LineParser::kMaxBannerLines + 5; ++i) text += "not motioncal\n";
  const auto r = feed_whole(kMotionCal, text);
  EXPECT_EQ(r.stats.banner, static_cast<uint64_t>(LineParser::kMaxBannerLines));
  EXPECT_EQ(r.stats.count(RejectReason::UnknownLine), 5u);  // a wrong protocol still shows
}

TEST(MotionCalParser, ResetStartsAFreshLineAndAFreshBanner) {
  MotionCalParser p;
  ParseOutput out;
  p.feed(std::string_view("Raw:1,2,3,4,5,6,7,8,9\nRaw:1,2,3"), 0.0, out);
  p.reset();  // reconnect: the partial line must not glue onto the next one
  p.feed(std::string_view("booting\nRaw:1,2,3,4,5,6,7,8,9\n"), 1.0, out);
  EXPECT_EQ(out.samples.size(), 2u);
  EXPECT_EQ(p.stats().banner, 1u);
  EXPECT_EQ(p.stats().total_rejected(), 0u);
}

}  // namespace
}  // namespace lodestone
