// VectorNav $VNYMR/$VNMAR/$VNMAG on sentences with real checksums (computed independently when the
// test was written): gauss to uT, checksum and CRC-16 verification, orientation consistency.
#include <gtest/gtest.h>

#include "protocol_test_util.h"
#include "protocols/checksums.h"
#include "protocols/mag_scale.h"
#include "protocols/vectornav_parser.h"

namespace lodestone {
namespace {

using test::expect_vec_near;
using test::feed_whole;

const test::ParserFactory kVn = test::factory<VectorNavParser>(VectorNavOptions{});

const std::string kYmr1 =
    "$VNYMR,+010.071,-000.278,-002.026,+01.0465,-00.2433,+02.7253,-00.464,+00.038,-09.791,-00.005,+00.001,-00.002*58";
const std::string kYmr2 =
    "$VNYMR,+010.112,-000.301,-002.011,+01.0470,-00.2441,+02.7249,-00.459,+00.041,-09.789,-00.004,+00.002,-00.001*55";

TEST(Checksums, MatchTheStandardCheckValues) {
  EXPECT_EQ(crc16_xmodem(std::string_view("123456789")), 0x31C3);
  const std::string s = "123456789";
  EXPECT_EQ(crc16_modbus(std::span(reinterpret_cast<const std::uint8_t*>(s.data()), s.size())), 0x4B37);
  EXPECT_EQ(nmea_xor_checksum("VNRRG,06,14"), 0x5C);
}

TEST(VectorNavParser, DecodesYmrWithGaussToMicrotesla) {
  const auto r = feed_whole(kVn, kYmr1 + "\r\n" + kYmr2 + "\r\n", 3.0);
  ASSERT_EQ(r.out.samples.size(), 2u);
  const RawSample& s = r.out.samples[0];
  EXPECT_EQ(s.t, 3.0);
  expect_vec_near(s.mag, 104.65, -24.33, 272.53, 1e-9);
  expect_vec_near(*s.accel, -0.464, 0.038, -9.791);
  expect_vec_near(*s.gyro, -0.005, 0.001, -0.002);
  EXPECT_TRUE(s.orientation.has_value());
  EXPECT_EQ(r.stats.total_rejected(), 0u);
  test::expect_split_invariant(kVn, kYmr1 + "\r\n" + kYmr2 + "\n");
}

TEST(VectorNavParser, DecodesMarAndMagAndAcceptsCrc16AndLowerCaseHex) {
  const std::string text =
      "$VNMAR,+00.2100,-00.0500,+00.4400,-00.021,+00.013,-09.806,+00.001,-00.002,+00.003*6F\n"
      "$VNMAG,+00.2100,-00.0500,+00.4400*7a\n"
      "$VNMAG,+00.2100,-00.0500,+00.4400*C187\n";
  const auto r = feed_whole(kVn, text);
  ASSERT_EQ(r.out.samples.size(), 3u);
  expect_vec_near(r.out.samples[0].mag, 21, -5, 44, 1e-9);
  expect_vec_near(*r.out.samples[0].accel, -0.021, 0.013, -9.806);
  EXPECT_FALSE(r.out.samples[0].orientation.has_value());
  EXPECT_FALSE(r.out.samples[1].accel.has_value());
  expect_vec_near(r.out.samples[2].mag, 21, -5, 44, 1e-9);
}

TEST(VectorNavParser, CountsChecksumAndFieldRejects) {
  std::string bad_cs = kYmr1;
  bad_cs.back() = '9';  // *59 instead of *58
  std::string flipped = kYmr1;
  flipped[20] = '9';  // a digit corrupted on the wire, checksum unchanged
  const std::string text =
      kYmr1 + "\n" +
      bad_cs + "\n" +                                        // checksum
      flipped + "\n" +                                       // checksum
      kYmr1.substr(0, kYmr1.size() - 3) + "\n" +             // no '*': checksum (required)
      "$VNMAG,+00.2100,-00.0500,+00.4400*C188\n" +           // CRC-16 wrong: checksum
      "$VNMAG,+00.2100,-00.0500,+00.4400*7G\n" +             // not hex: checksum
      "$VNYMR,+010.071,-000.278,-002.026,+01.0465,-00.2433,+02.7253,-00.464,+00.038,-09.791,-00.005,+00.001*45\n"
      "$VNYMR,+010.071,-000.278,-002.026,nan,-00.2433,+02.7253,-00.464,+00.038,-09.791,-00.005,+00.001,-00.002*3A\n"
      "$VNYMR,+010.071,-000.278,-002.026,+99.0000,-00.2433,+02.7253,-00.464,+00.038,-09.791,-00.005,+00.001,-00.002*5E\n"
      "$VNYMR,+010.071,-000.278,-002.026,+01.0465,-00.2433,+02.7253,-00.464,+00.038,-09.791,-00.005,+00.001,-00.0x2*10\n"
      "$VNRRG,06,14*5C\n"                                    // a register reply: ignored
      "$GPGGA,123519,4807.038,N,01131.000,E,1,08,0.9,545.4,M,46.9,M,,*47\n"  // other talker: unknown
      "-00.005,+00.001,-00.002*58\n"                         // the tail of a cut sentence: unknown
      "junk before the dollar" + kYmr2 + "\n";               // accepted: text before '$' skipped
  const auto r = feed_whole(kVn, text);
  EXPECT_EQ(r.stats.accepted, 2u);
  EXPECT_EQ(r.stats.count(RejectReason::Checksum), 5u);
  EXPECT_EQ(r.stats.count(RejectReason::FieldCount), 1u);
  EXPECT_EQ(r.stats.count(RejectReason::NanOrInf), 1u);
  EXPECT_EQ(r.stats.count(RejectReason::OutOfRange), 1u);   // 9900 uT
  EXPECT_EQ(r.stats.count(RejectReason::BadNumber), 1u);
  EXPECT_EQ(r.stats.count(RejectReason::UnknownLine), 2u);
  EXPECT_EQ(r.stats.ignored, 1u);
  EXPECT_EQ(r.stats.total_rejected(), 11u);
  test::expect_split_invariant(kVn, text);
}

TEST(VectorNavParser, ChecksumCanBeOptional) {
  VectorNavOptions o;
  o.require_checksum = false;
  const auto r = feed_whole(test::factory<VectorNavParser>(o), "$VNMAG,+00.2100,-00.0500,+00.4400\n");
  EXPECT_EQ(r.stats.accepted, 1u);
}

TEST(VectorNavParser, OrientationAgreesWithTheAccelerometerAtRest) {
  // Level, rolled 90 deg right, and yawed 45 / pitched 30 / rolled -20: gravity from the attitude
  // must point where a resting accelerometer (specific force, "up") points.
  const std::string text =
      "$VNYMR,+000.000,+000.000,+000.000,+00.2000,-00.1000,+00.4000,+00.000,+00.000,-09.807,+00.000,+00.000,+00.000*5F\n"
      "$VNYMR,+000.000,+000.000,+090.000,+00.2000,-00.1000,+00.4000,+00.000,-09.807,+00.000,+00.000,+00.000,+00.000*56\n"
      "$VNYMR,+045.000,+030.000,-020.000,+00.2000,-00.1000,+00.4000,+00.000,+00.000,-09.807,+00.000,+00.000,+00.000*59\n";
  const auto r = feed_whole(kVn, text);
  ASSERT_EQ(r.out.samples.size(), 3u);
  for (int i = 0; i < 2; ++i) {
    RawSample s = r.out.samples[static_cast<size_t>(i)];
    const Vec3 up_orientation = *s.up_in_sensor();
    s.orientation.reset();
    const Vec3 up_accel = s.up_in_sensor()->normalized();
    EXPECT_NEAR((up_orientation - up_accel).norm(), 0.0, 1e-9) << i;
  }
  // Third: the attitude's up vector, rotated back to the world, is world up; its z in the body
  // follows the closed form cos(pitch) cos(roll) (negated: VectorNav's z points down).
  const RawSample& s = r.out.samples[2];
  const Vec3 up = *s.up_in_sensor();
  EXPECT_NEAR(up.z(), -std::cos(30 * kRadPerDeg) * std::cos(-20 * kRadPerDeg), 1e-12);
  EXPECT_NEAR((*s.orientation * up - Vec3::UnitZ()).norm(), 0.0, 1e-12);
}

}  // namespace
}  // namespace lodestone
