// The Shimmer3 stored calibration (the 84-byte 0x2D read-out: 4 blocks of offset, sensitivity and
// alignment) and its application, which turns raw counts into sensor units in the device frame.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>

#include <Eigen/Core>

#include "field/field_components.h"

namespace lodestone {

struct InertialCalibration {
  Vec3 offset = Vec3::Zero();           // raw counts
  Vec3 sensitivity = Vec3::Ones();      // counts per unit (LSB/gauss for the magnetometer)
  Eigen::Matrix3d alignment = Eigen::Matrix3d::Identity();  // device axes from sensor axes

  // Shimmer's model: calibrated = alignment^-1 * diag(sensitivity)^-1 * (raw - offset).
  // The returned matrix is that product, so apply() is raw -> matrix * (raw - offset).
  Eigen::Matrix3d transform() const;
  Vec3 apply(const Vec3& raw) const { return transform() * (raw - offset); }
  // Sensitivities finite and positive, alignment invertible: an erased block (all 0xFF) is not.
  bool usable() const;

  // One 21-byte block: offset 3 x int16 BE, sensitivity 3 x int16 BE, alignment 9 x int8 / 100
  // (row-major). nullopt when the block is not usable.
  static std::optional<InertialCalibration> decode(std::span<const std::uint8_t> block21);
};

struct Shimmer3Calibration {
  static constexpr std::size_t kBlockBytes = 21;
  static constexpr std::size_t kBytes = 84;
  // Block order in the read-out, as BtStream stores them in its information memory.
  enum Block : std::size_t { AnalogAccel = 0, Gyro = 1, Magnetometer = 2, WideRangeAccel = 3 };
  std::array<std::optional<InertialCalibration>, 4> blocks;

  // Decodes the 84 bytes that follow the 0x2D response byte (fewer bytes: all blocks empty).
  static Shimmer3Calibration decode(std::span<const std::uint8_t> bytes84);
};

}  // namespace lodestone
