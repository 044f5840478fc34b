// Decoding and applying Shimmer3 calibration blocks. Alignment entries are int8 hundredths, so a
// stored +-1 is written as +-100.
#include "protocols/shimmer3_calibration.h"

#include <cmath>

#include <Eigen/LU>

namespace lodestone {

namespace {
double be_int16(const std::uint8_t* p) { return static_cast<std::int16_t>((p[0] << 8) | p[1]); }
}  // namespace

Eigen::Matrix3d InertialCalibration::transform() const {
  return alignment.inverse() * sensitivity.cwiseInverse().asDiagonal();
}

bool InertialCalibration::usable() const {
  for (int i = 0; i < 3; ++i)
    if (!std::isfinite(sensitivity[i]) || !(sensitivity[i] > 0.0) || !std::isfinite(offset[i])) return false;
  return alignment.allFinite() && std::abs(alignment.determinant()) > 1e-6;
}

std::optional<InertialCalibration> InertialCalibration::decode(std::span<const std::uint8_t> b) {
  if (b.size() < Shimmer3Calibration::kBlockBytes) return std::nullopt;
  InertialCalibration c;
  for (int i = 0; i < 3; ++i) {
    c.offset[i] = be_int16(&b[static_cast<std::size_t>(2 * i)]);
    c.sensitivity[i] = be_int16(&b[static_cast<std::size_t>(6 + 2 * i)]);
  }
  for (int r = 0; r < 3; ++r)
    for (int k = 0; k < 3; ++k)
      c.alignment(r, k) = static_cast<std::int8_t>(b[static_cast<std::size_t>(12 + 3 * r + k)]) / 100.0;
  if (!c.usable()) return std::nullopt;
  return c;
}

Shimmer3Calibration Shimmer3Calibration::decode(std::span<const std::uint8_t> bytes) {
  Shimmer3Calibration c;
  if (bytes.size() < kBytes) return c;
  for (std::size_t i = 0; i < 4; ++i) c.blocks[i] = InertialCalibration::decode(bytes.subspan(i * kBlockBytes, kBlockBytes));
  return c;
}

}  // namespace lodestone
