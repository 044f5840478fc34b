// Bounds beyond which a decoded value is corrupt rather than a measurement: every parser checks its
// samples against them after unit conversion and counts a failure as out_of_range.
#pragma once

#include <optional>

#include "field/raw_sample.h"
#include "protocols/parse_stats.h"

namespace lodestone {

struct PlausibilityLimits {
  // +-50 G is the largest full scale of the MEMS magnetometers these protocols carry (LSM303AH);
  // the Earth's field is 25-65 uT, so anything larger is a corrupt line.
  double max_abs_mag_ut = 5000.0;
  // Twice the +-16 g of the accelerometers on these boards.
  double max_abs_accel = 32.0 * 9.80665;  // m/s^2
  // Twice the +-4000 deg/s of the fastest consumer gyroscopes.
  double max_abs_gyro = 140.0;             // rad/s

  // OutOfRange when a component is non-finite after conversion or beyond its bound.
  std::optional<RejectReason> check(const RawSample& s) const;
};

}  // namespace lodestone
