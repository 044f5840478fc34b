// Input checks for the calibration fits: finite values, counts, stuck axes, planarity. Each
// message names the problem and what the user should do about it.
#include "calibration/sample_checks.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include <Eigen/Eigenvalues>

#include "calibration/calibration.h"

namespace lodestone {

namespace {
const char* axis_name(int k) { return k == 0 ? "x" : k == 1 ? "y" : "z"; }
}  // namespace

std::vector<Vec3> magnetometer_points(std::span<const RawSample> samples, bool skip_non_finite,
                                      std::size_t* skipped) {
  std::vector<Vec3> points;
  points.reserve(samples.size());
  std::size_t dropped = 0;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    if (samples[i].mag.allFinite()) {
      points.push_back(samples[i].mag);
    } else if (skip_non_finite) {
      ++dropped;
    } else {
      throw CalibrationError(CalibrationError::Code::NonFinite,
                             "sample " + std::to_string(i) + " (t = " + std::to_string(samples[i].t) +
                                 " s) has a non-finite magnetometer value");
    }
  }
  if (skipped) *skipped = dropped;
  return points;
}

void require_finite(std::span<const Vec3> points) {
  for (std::size_t i = 0; i < points.size(); ++i)
    if (!points[i].allFinite())
      throw CalibrationError(CalibrationError::Code::NonFinite,
                             "sample " + std::to_string(i) + " has a non-finite magnetometer value");
}

void require_samples(std::size_t n, std::size_t minimum, std::string_view what) {
  if (n < minimum)
    throw CalibrationError(CalibrationError::Code::TooFewSamples,
                           std::string(what) + " needs at least " + std::to_string(minimum) + " samples, got " +
                               std::to_string(n));
}

void require_live_axes(std::span<const Vec3> points, unsigned axes, const StuckAxisParams& params) {
  if (points.empty()) return;
  const double n = static_cast<double>(points.size());
  std::vector<double> values(points.size());
  for (int k = 0; k < 3; ++k) {
    if (!(axes & (1u << k))) continue;
    double mean = 0.0;
    for (std::size_t i = 0; i < points.size(); ++i) mean += (values[i] = points[i][k]);
    mean /= n;
    double var = 0.0;
    for (double v : values) var += (v - mean) * (v - mean);
    const double sd = std::sqrt(var / n);
    if (sd < params.min_std_ut)
      throw CalibrationError(CalibrationError::Code::StuckAxis,
                             std::string("sensor axis ") + axis_name(k) + " does not move (std " + std::to_string(sd) +
                                 " uT over " + std::to_string(points.size()) + " samples): the sensor is not rotating or the axis is stuck");
    // A register that stopped updating repeats one exact value while the others move.
    std::sort(values.begin(), values.end());
    std::size_t run = 1, longest = 1;
    for (std::size_t i = 1; i < values.size(); ++i) {
      run = values[i] == values[i - 1] ? run + 1 : 1;
      longest = std::max(longest, run);
    }
    if (static_cast<double>(longest) > params.max_repeat_fraction * n)
      throw CalibrationError(CalibrationError::Code::StuckAxis,
                             std::string("sensor axis ") + axis_name(k) + " repeats one value in " + std::to_string(longest) +
                                 " of " + std::to_string(points.size()) + " samples: the axis is stuck or saturated");
  }
}

PointSpread point_spread(std::span<const Vec3> points) {
  PointSpread s;
  if (points.empty()) return s;
  for (const auto& p : points) s.mean += p;
  s.mean /= static_cast<double>(points.size());
  Mat3 cov = Mat3::Zero();
  for (const auto& p : points) {
    const Vec3 d = p - s.mean;
    cov.noalias() += d * d.transpose();
  }
  cov /= static_cast<double>(points.size());
  Eigen::SelfAdjointEigenSolver<Mat3> eig(cov);
  const Vec3 ev = eig.eigenvalues().cwiseMax(0.0);
  s.std_along_axes = ev.cwiseSqrt();
  s.normal = eig.eigenvectors().col(0);
  s.thickness = ev[2] > 0 ? std::sqrt(ev[0] / ev[2]) : 0.0;
  return s;
}

PointSpread require_surface_input(std::span<const Vec3> points, std::size_t minimum, std::string_view what,
                                  double min_thickness) {
  require_finite(points);
  require_samples(points.size(), minimum, what);
  require_live_axes(points);
  const PointSpread s = point_spread(points);
  if (s.thickness < min_thickness) {
    char buf[320];
    std::snprintf(buf, sizeof buf,
                  "%.*s: the samples lie in a plane (thickness %.3f of their spread, normal %.2f %.2f %.2f); "
                  "rotate the sensor about all three axes, or fit a circle for a planar rotation",
                  static_cast<int>(what.size()), what.data(), s.thickness, s.normal.x(), s.normal.y(), s.normal.z());
    throw CalibrationError(CalibrationError::Code::Planar, buf);
  }
  return s;
}

}  // namespace lodestone
