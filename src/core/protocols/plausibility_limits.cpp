// The plausibility check shared by all parsers.
// A value that overflowed to infinity during unit conversion is absurd, not a NaN from the device.
#include "protocols/plausibility_limits.h"

#include <cmath>

namespace lodestone {

namespace {
bool within(const Vec3& v, double bound) {
  return std::isfinite(v.x()) && std::isfinite(v.y()) && std::isfinite(v.z()) &&
         std::abs(v.x()) <= bound && std::abs(v.y()) <= bound && std::abs(v.z()) <= bound;
}
}  // namespace

std::optional<RejectReason> PlausibilityLimits::check(const RawSample& s) const {
  if (!within(s.mag, max_abs_mag_ut)) return RejectReason::OutOfRange;
  if (s.accel && !within(*s.accel, max_abs_accel)) return RejectReason::OutOfRange;
  if (s.gyro && !within(*s.gyro, max_abs_gyro)) return RejectReason::OutOfRange;
  return std::nullopt;
}

}  // namespace lodestone
