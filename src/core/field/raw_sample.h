// One timestamped reading as it leaves a protocol parser or an importer: magnetometer in uT (sensor
// frame) with the optional accelerometer, gyroscope and device-to-world orientation.
#pragma once

#include <optional>
#include <string>

#include <Eigen/Geometry>

#include "field/field_components.h"

namespace lodestone {

struct RawSample {
  double t = 0.0;                     // seconds
  Vec3 mag = Vec3::Zero();            // uT, sensor frame
  std::optional<Vec3> accel;          // m/s^2, sensor frame
  std::optional<Vec3> gyro;           // rad/s, sensor frame
  std::optional<Eigen::Quaterniond> orientation;  // device -> world (world z up)

  // Gravity direction as an "up" vector in the sensor frame: from the orientation when known,
  // else from the accelerometer. Used for tilt compensation.
  std::optional<Vec3> up_in_sensor() const;
  ComponentValues components() const { return compute_components(mag, up_in_sensor()); }
};

}  // namespace lodestone
