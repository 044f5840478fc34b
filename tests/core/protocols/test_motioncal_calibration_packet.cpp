// The MotionCal host-to-device calibration packet against a test vector computed independently
// (Python struct + a bitwise CRC-16/MODBUS) when the test was written.
#include <gtest/gtest.h>

#include <limits>
#include <stdexcept>

#include "protocols/motioncal_calibration_packet.h"

namespace lodestone {
namespace {

MotionCalCalibration example() {
  MotionCalCalibration c;
  c.accel_zero_g = Vec3(0.1, -0.2, 0.05);
  c.gyro_zero_rate = Vec3(0.001, -0.002, 0.0005);
  c.hard_iron_ut = Vec3(12.5, -7.25, 30.75);
  c.field_ut = 47.5;
  c.soft_iron << 1.02, 0.015, -0.02,  //
      0.015, 0.98, 0.005,             //
      -0.02, 0.005, 1.01;
  return c;
}

const std::array<std::uint8_t, 68> kExpected{
    0x75, 0x54, 0xCD, 0xCC, 0xCC, 0x3D, 0xCD, 0xCC, 0x4C, 0xBE, 0xCD, 0xCC, 0x4C, 0x3D, 0x6F, 0x12, 0x83,
    0x3A, 0x6F, 0x12, 0x03, 0xBB, 0x6F, 0x12, 0x03, 0x3A, 0x00, 0x00, 0x48, 0x41, 0x00, 0x00, 0xE8, 0xC0,
    0x00, 0x00, 0xF6, 0x41, 0x00, 0x00, 0x3E, 0x42, 0x5C, 0x8F, 0x82, 0x3F, 0x48, 0xE1, 0x7A, 0x3F, 0xAE,
    0x47, 0x81, 0x3F, 0x8F, 0xC2, 0x75, 0x3C, 0x0A, 0xD7, 0xA3, 0xBC, 0x0A, 0xD7, 0xA3, 0x3B, 0x13, 0x5A};

TEST(MotionCalCalibrationPacket, MatchesTheTestVectorByteForByte) {
  const auto p = build_motioncal_calibration_packet(example());
  EXPECT_EQ(p, kExpected);
  EXPECT_EQ(p[66], 0x13);  // CRC 0x5A13, little-endian
  EXPECT_EQ(p[67], 0x5A);
}

TEST(MotionCalCalibrationPacket, RoundTripsAndRejectsCorruption) {
  const auto p = build_motioncal_calibration_packet(example());
  const auto c = parse_motioncal_calibration_packet(p);
  ASSERT_TRUE(c.has_value());
  EXPECT_NEAR(c->hard_iron_ut.y(), -7.25, 1e-6);
  EXPECT_NEAR(c->field_ut, 47.5, 1e-6);
  EXPECT_NEAR(c->soft_iron(2, 1), 0.005, 1e-7);  // mirrored from [1][2]
  EXPECT_NEAR(c->soft_iron(1, 0), 0.015, 1e-7);
  for (size_t i = 0; i < p.size(); ++i) {
    auto q = p;
    q[i] ^= 0x01;
    EXPECT_FALSE(parse_motioncal_calibration_packet(q)) << "bit flip in byte " << i;
  }
  EXPECT_FALSE(parse_motioncal_calibration_packet(std::span(p).first(67)));
}

TEST(MotionCalCalibrationPacket, RefusesValuesThatAreNotFiniteFloats) {
  MotionCalCalibration c = example();
  c.field_ut = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(build_motioncal_calibration_packet(c), std::invalid_argument);
  c = example();
  c.hard_iron_ut.x() = 1e300;
  EXPECT_THROW(build_motioncal_calibration_packet(c), std::invalid_argument);
}

}  // namespace
}  // namespace lodestone
