// The 68-byte calibration packet MotionCal sends from host to device ('u', 'T', 16 float32, CRC-16),
// so Lodestone's calibration page can store a fit in a MotionCal-compatible sketch.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>

#include <Eigen/Core>

#include "field/field_components.h"

namespace lodestone {

inline constexpr std::size_t kMotionCalPacketBytes = 68;
inline constexpr std::uint8_t kMotionCalPacketMagic0 = 117;  // 'u'
inline constexpr std::uint8_t kMotionCalPacketMagic1 = 84;   // 'T'

// What the packet carries, in the units Adafruit_Sensor_Calibration stores.
struct MotionCalCalibration {
  Vec3 accel_zero_g = Vec3::Zero();    // m/s^2; MotionCal itself sends zeros
  Vec3 gyro_zero_rate = Vec3::Zero();  // rad/s; MotionCal itself sends zeros
  Vec3 hard_iron_ut = Vec3::Zero();    // V, subtracted from the raw reading
  double field_ut = 50.0;              // B, the fitted field magnitude
  // invW, applied after the hard iron is removed. Symmetric: the packet carries [0][0], [1][1],
  // [2][2], [0][1], [0][2], [1][2], and the parse mirrors the upper triangle.
  Eigen::Matrix3d soft_iron = Eigen::Matrix3d::Identity();
};

// Layout: 117, 84, then little-endian float32 accel_zero_g[3], gyro_zero_rate[3], hard_iron[3],
// field, invW[0][0], [1][1], [2][2], [0][1], [0][2], [1][2], then crc16_modbus(bytes 0..65) LE.
// Throws std::invalid_argument when a value is not finite or does not fit a float32.
std::array<std::uint8_t, kMotionCalPacketBytes> build_motioncal_calibration_packet(const MotionCalCalibration& c);

// The device side, for tests and the simulator: nullopt unless the packet is 68 bytes with the
// magic, a correct CRC and finite values.
std::optional<MotionCalCalibration> parse_motioncal_calibration_packet(std::span<const std::uint8_t> bytes);

}  // namespace lodestone
