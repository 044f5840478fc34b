// Helpers shared by the calibration tests: magnetometer points of synthetic rotations with a
// given offset, soft iron, coverage and noise.
#pragma once

#include <vector>

#include "calibration/synthetic_rotation.h"

namespace lodestone::test {

inline std::vector<Vec3> points_of(const std::vector<RawSample>& samples) {
  std::vector<Vec3> p;
  p.reserve(samples.size());
  for (const auto& s : samples) p.push_back(s.mag);
  return p;
}

inline std::vector<Vec3> rotation_points(const Vec3& offset, RotationCoverage coverage, int n, std::uint64_t seed,
                                         const Mat3& soft_iron = Mat3::Identity(), double noise = 0.5) {
  SyntheticSensor sensor;
  sensor.offset = offset;
  sensor.soft_iron = soft_iron;
  sensor.noise_ut = noise;
  RotationOptions o;
  o.coverage = coverage;
  o.samples = n;
  o.seed = seed;
  return points_of(synthetic_rotation(sensor, o));
}

}  // namespace lodestone::test
