// Building and checking MotionCal calibration packets. Floats are written byte by byte, so the
// packet is little-endian on any host.
#include "protocols/motioncal_calibration_packet.h"

#include <bit>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "protocols/checksums.h"

namespace lodestone {

namespace {

constexpr std::size_t kFloatCount = 16;

std::array<double, kFloatCount> packet_values(const MotionCalCalibration& c) {
  const Eigen::Matrix3d& w = c.soft_iron;
  return {c.accel_zero_g.x(), c.accel_zero_g.y(), c.accel_zero_g.z(),
          c.gyro_zero_rate.x(), c.gyro_zero_rate.y(), c.gyro_zero_rate.z(),
          c.hard_iron_ut.x(), c.hard_iron_ut.y(), c.hard_iron_ut.z(),
          c.field_ut,
          w(0, 0), w(1, 1), w(2, 2), w(0, 1), w(0, 2), w(1, 2)};
}

}  // namespace

std::array<std::uint8_t, kMotionCalPacketBytes> build_motioncal_calibration_packet(const MotionCalCalibration& c) {
  std::array<std::uint8_t, kMotionCalPacketBytes> p{};
  p[0] = kMotionCalPacketMagic0;
  p[1] = kMotionCalPacketMagic1;
  const auto values = packet_values(c);
  for (std::size_t i = 0; i < kFloatCount; ++i) {
    const double v = values[i];
    if (!std::isfinite(v) || std::abs(v) > std::numeric_limits<float>::max())
      throw std::invalid_argument("MotionCal calibration value " + std::to_string(i) + " is not a finite float");
    const auto bits = std::bit_cast<std::uint32_t>(static_cast<float>(v));
    for (std::size_t b = 0; b < 4; ++b) p[2 + 4 * i + b] = static_cast<std::uint8_t>(bits >> (8 * b));
  }
  const std::uint16_t crc = crc16_modbus(std::span(p).first(kMotionCalPacketBytes - 2));
  p[66] = static_cast<std::uint8_t>(crc & 0xFF);
  p[67] = static_cast<std::uint8_t>(crc >> 8);
  return p;
}

std::optional<MotionCalCalibration> parse_motioncal_calibration_packet(std::span<const std::uint8_t> bytes) {
  if (bytes.size() != kMotionCalPacketBytes) return std::nullopt;
  if (bytes[0] != kMotionCalPacketMagic0 || bytes[1] != kMotionCalPacketMagic1) return std::nullopt;
  if (crc16_modbus(bytes) != 0) return std::nullopt;  // the residue of a correct CRC appended LE
  std::array<double, kFloatCount> v{};
  for (std::size_t i = 0; i < kFloatCount; ++i) {
    std::uint32_t bits = 0;
    for (std::size_t b = 0; b < 4; ++b) bits |= static_cast<std::uint32_t>(bytes[2 + 4 * i + b]) << (8 * b);
    v[i] = std::bit_cast<float>(bits);
    if (!std::isfinite(v[i])) return std::nullopt;
  }
  MotionCalCalibration c;
  c.accel_zero_g = Vec3(v[0], v[1], v[2]);
  c.gyro_zero_rate = Vec3(v[3], v[4], v[5]);
  c.hard_iron_ut = Vec3(v[6], v[7], v[8]);
  c.field_ut = v[9];
  c.soft_iron << v[10], v[13], v[14],  //
      v[13], v[11], v[15],             //
      v[14], v[15], v[12];
  return c;
}

}  // namespace lodestone
