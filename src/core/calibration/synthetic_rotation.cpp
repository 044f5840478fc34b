// Seeded synthetic rotations: uniform random quaternions (normalised 4-D Gaussians) for the sphere,
// a jittered sweep for a plane.
#include "calibration/synthetic_rotation.h"

#include <cmath>
#include <numbers>
#include <random>

namespace lodestone {

namespace {

RawSample reading(const SyntheticSensor& sensor, const Eigen::Quaterniond& q, const Vec3& field_world,
                  double gravity, double t, std::mt19937_64& rng) {
  std::normal_distribution<double> mag_noise(0.0, sensor.noise_ut);
  std::normal_distribution<double> acc_noise(0.0, sensor.accel_noise_ms2);
  const Eigen::Quaterniond inv = q.conjugate();
  const Vec3 b = inv * field_world;
  RawSample s;
  s.t = t;
  s.mag = sensor.soft_iron * b + sensor.offset + Vec3(mag_noise(rng), mag_noise(rng), mag_noise(rng));
  s.accel = inv * Vec3(0, 0, gravity) + Vec3(acc_noise(rng), acc_noise(rng), acc_noise(rng));
  s.orientation = q;
  return s;
}

}  // namespace

std::vector<RawSample> synthetic_rotation(const SyntheticSensor& sensor, const RotationOptions& options) {
  std::mt19937_64 rng(options.seed);
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<RawSample> out;
  const int n = std::max(options.samples, 0);
  out.reserve(static_cast<std::size_t>(n));
  // Aligns the rotation axis (the sensor axis normal to the plane) with world up.
  const Vec3 axis = Vec3::Unit(rotation_axis(options.plane));
  const Eigen::Quaterniond align = Eigen::Quaterniond::FromTwoVectors(axis, Vec3::UnitZ());
  while (static_cast<int>(out.size()) < n) {
    const double t = static_cast<double>(out.size()) / options.rate_hz;
    Eigen::Quaterniond q;
    if (options.coverage == RotationCoverage::Plane) {
      const double angle = 2.0 * std::numbers::pi * (static_cast<double>(out.size()) + unit(rng)) / n;
      q = Eigen::Quaterniond(Eigen::AngleAxisd(angle, Vec3::UnitZ())) * align;
    } else {
      q = Eigen::Quaterniond(gauss(rng), gauss(rng), gauss(rng), gauss(rng)).normalized();
      if (options.coverage == RotationCoverage::UpperHalf && (q.conjugate() * options.field_world).z() <= 0) continue;
    }
    out.push_back(reading(sensor, q, options.field_world, options.gravity_ms2, t, rng));
  }
  return out;
}

std::vector<RawSample> synthetic_static(const SyntheticSensor& sensor, const Eigen::Quaterniond& orientation,
                                        const Vec3& field_world, int count, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<RawSample> out;
  for (int i = 0; i < count; ++i) out.push_back(reading(sensor, orientation, field_world, 9.80665, i / 50.0, rng));
  return out;
}

}  // namespace lodestone
