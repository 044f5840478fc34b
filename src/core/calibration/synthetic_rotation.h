// Synthetic calibration data for tests, benchmarks and the CLI demo: a magnetometer with a known
// hard-iron offset and soft-iron matrix, rotated over the sphere or about one axis, with noise.
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Geometry>

#include "calibration/calibration.h"
#include "calibration/circle_fit.h"
#include "field/raw_sample.h"
#include "sim/demo_site.h"

namespace lodestone {

// raw = W b + V + n, b the true field in the sensor frame (notes A3's measurement model).
struct SyntheticSensor {
  Vec3 offset = Vec3::Zero();          // V, uT
  Mat3 soft_iron = Mat3::Identity();   // W
  double noise_ut = 0.5;               // per axis, Table III's static standard deviations
  double accel_noise_ms2 = 0.02;       // ours: a phone accelerometer at rest
};

// Paper Table II: hard-iron offsets of the two sensors.
inline const Vec3 kShimmerOffsetUt{15.00, 7.25, -11.25};
inline const Vec3 kSmartphoneOffsetUt{3.67, 0.16, 4.52};

enum class RotationCoverage {
  FullSphere,  // uniformly random orientations
  UpperHalf,   // only orientations whose sensor-frame field has z > 0 (half the sphere covered)
  Plane,       // about the axis normal to `plane`, that axis held vertical, one full turn
};

struct RotationOptions {
  RotationCoverage coverage = RotationCoverage::FullSphere;
  RotationPlane plane = RotationPlane::XY;  // for Plane: XY rotates about z' as in the paper's Figures 2-3
  int samples = 1000;
  double rate_hz = 50.0;                    // ours: a typical magnetometer output rate
  Vec3 field_world = DemoField::earth_field();  // the demo site: 48.7 uT, 66.4 deg inclination, world z up
  double gravity_ms2 = 9.80665;
  std::uint64_t seed = 1;
};

// Samples with t, mag, accel (the reaction to gravity) and the true device-to-world orientation.
std::vector<RawSample> synthetic_rotation(const SyntheticSensor& sensor, const RotationOptions& options = {});

// `count` readings of a sensor held still with `orientation` (device -> world) in `field_world`.
std::vector<RawSample> synthetic_static(const SyntheticSensor& sensor, const Eigen::Quaterniond& orientation,
                                        const Vec3& field_world, int count, std::uint64_t seed = 1);

}  // namespace lodestone
