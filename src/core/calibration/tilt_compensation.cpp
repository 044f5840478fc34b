// Roll, pitch and heading after AN4248, computed in the NED body frame whatever the device frame;
// V and H come from compute_components so every part of Lodestone agrees on them.
#include "calibration/tilt_compensation.h"

#include <cmath>
#include <numbers>

namespace lodestone {

namespace {

// Device axes to NED body axes (x forward, y right, z down).
Vec3 to_ned(const Vec3& v, DeviceFrame frame) {
  return frame == DeviceFrame::Ned ? v : Vec3(v.y(), v.x(), -v.z());
}

}  // namespace

TiltStatus tilt_status(const Vec3& accel, const TiltParams& params) {
  if (!accel.allFinite() || !(accel.norm() > 1e-6)) return TiltStatus::NoGravity;
  return std::abs(accel.norm() - params.gravity_ms2) > params.max_accel_deviation_ms2 ? TiltStatus::Moving
                                                                                      : TiltStatus::Ok;
}

std::optional<Attitude> attitude_from_accel(const Vec3& accel, const TiltParams& params) {
  if (tilt_status(accel, params) == TiltStatus::NoGravity) return std::nullopt;
  // AN4248 writes its equations for the gravity direction in the body frame, i.e. down = -a.
  const Vec3 g = -to_ned(accel, params.frame).normalized();
  Attitude a;
  a.roll_rad = std::atan2(g.y(), g.z());
  a.pitch_rad = std::atan2(-g.x(), g.y() * std::sin(a.roll_rad) + g.z() * std::cos(a.roll_rad));
  return a;
}

std::optional<TiltReading> tilt_compensate(const Vec3& mag_calibrated, const Vec3& accel, const TiltParams& params) {
  if (tilt_status(accel, params) != TiltStatus::Ok || !mag_calibrated.allFinite()) return std::nullopt;
  TiltReading r;
  r.attitude = *attitude_from_accel(accel, params);
  r.accel_deviation_ms2 = std::abs(accel.norm() - params.gravity_ms2);
  r.components = compute_components(mag_calibrated, accel);
  const Vec3 b = to_ned(mag_calibrated, params.frame);
  const double sr = std::sin(r.attitude.roll_rad), cr = std::cos(r.attitude.roll_rad);
  const double sp = std::sin(r.attitude.pitch_rad), cp = std::cos(r.attitude.pitch_rad);
  // De-rotate by roll then pitch (AN4248 eq. 22).
  const double bfx = b.x() * cp + b.y() * sp * sr + b.z() * sp * cr;
  const double bfy = b.y() * cr - b.z() * sr;
  double h = std::atan2(-bfy, bfx);
  if (h < 0) h += 2.0 * std::numbers::pi;
  r.heading_rad = h;
  return r;
}

}  // namespace lodestone
