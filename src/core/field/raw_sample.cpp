// Gravity direction for tilt compensation, preferring a full orientation over the accelerometer.
#include "field/raw_sample.h"

namespace lodestone {

std::optional<Vec3> RawSample::up_in_sensor() const {
  if (orientation) {
    // World up (0,0,1) expressed in the sensor frame.
    return orientation->conjugate() * Vec3::UnitZ();
  }
  if (accel && accel->allFinite() && accel->norm() > 1e-6) return *accel;
  return std::nullopt;
}

}  // namespace lodestone
