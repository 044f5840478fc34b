// Tilt compensation from an accelerometer: roll and pitch (AN4248 conventions), heading from the
// levelled field, and the vertical / horizontal components, gated when the device is accelerating.
#pragma once

#include <optional>

#include "field/field_components.h"

namespace lodestone {

// How the sensor axes sit in the device. The accelerometer always reads the reaction to gravity
// (pointing up at rest), as RawSample and compute_components assume.
enum class DeviceFrame {
  Android,  // x right, y forward (top edge), z out of the screen: Android / iOS sensor frame
  Ned,      // x forward, y right, z down: the body frame of AN4248 and most IMU breakouts
};

struct TiltParams {
  DeviceFrame frame = DeviceFrame::Android;
  double gravity_ms2 = 9.80665;             // standard gravity
  double max_accel_deviation_ms2 = 0.5;     // notes A3: gate on ||a| - g| < ~0.5 m/s^2
};

enum class TiltStatus {
  Ok,
  Moving,     // ||a| - g| above the gate: dynamic acceleration would tilt the "vertical"
  NoGravity,  // accelerometer missing, zero or non-finite
};

struct Attitude {
  double roll_rad = 0.0;   // about the forward axis, right side down positive
  double pitch_rad = 0.0;  // nose up positive
};

struct TiltReading {
  Attitude attitude;
  double heading_rad = 0.0;       // magnetic heading of the forward axis, clockwise from north, [0, 2 pi)
  // F, X', Y', Z', H' and the tilt-compensated V (positive down) and H, from compute_components.
  ComponentValues components{};
  double accel_deviation_ms2 = 0.0;
};

TiltStatus tilt_status(const Vec3& accel, const TiltParams& params = {});
// Roll and pitch from gravity alone (phi = atan2(a_y, a_z), theta = atan2(-a_x, a_y sin phi + a_z cos phi)
// in the NED body frame, AN4248); nullopt without usable gravity. Not gated: callers decide.
std::optional<Attitude> attitude_from_accel(const Vec3& accel, const TiltParams& params = {});
// Full tilt compensation of a calibrated magnetometer vector; nullopt unless tilt_status is Ok.
std::optional<TiltReading> tilt_compensate(const Vec3& mag_calibrated, const Vec3& accel, const TiltParams& params = {});

}  // namespace lodestone
