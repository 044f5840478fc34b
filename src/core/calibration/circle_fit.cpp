// Planar-rotation circle fit: Kasa's linear fit u^2 + v^2 = 2 a u + 2 b v + c, then Levenberg-Marquardt
// on |p - centre| - R; plus angular coverage and the combination of several planes.
#include "calibration/circle_fit.h"

#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include <Eigen/Cholesky>

#include "calibration/calibration_error.h"
#include "calibration/fit_result.h"
#include "calibration/sample_checks.h"

namespace lodestone {

std::string_view plane_key(RotationPlane p) {
  switch (p) {
    case RotationPlane::XY: return "xy";
    case RotationPlane::XZ: return "xz";
    case RotationPlane::YZ: return "yz";
  }
  return "xy";
}

std::optional<RotationPlane> plane_from_key(std::string_view key) {
  for (auto p : {RotationPlane::XY, RotationPlane::XZ, RotationPlane::YZ})
    if (plane_key(p) == key) return p;
  return std::nullopt;
}

std::array<int, 2> in_plane_axes(RotationPlane p) {
  switch (p) {
    case RotationPlane::XY: return {0, 1};
    case RotationPlane::XZ: return {0, 2};
    case RotationPlane::YZ: return {1, 2};
  }
  return {0, 1};
}

int rotation_axis(RotationPlane p) { return 3 - in_plane_axes(p)[0] - in_plane_axes(p)[1]; }

AngularCoverage angular_coverage(std::span<const Vec2> points, const Vec2& centre, int sectors) {
  AngularCoverage cov;
  cov.sectors = std::max(sectors, 1);
  std::vector<int> counts(static_cast<std::size_t>(cov.sectors), 0);
  const double width = 2.0 * std::numbers::pi / cov.sectors;
  for (const auto& p : points) {
    const Vec2 d = p - centre;
    double a = std::atan2(d.y(), d.x());
    if (a < 0) a += 2.0 * std::numbers::pi;
    const int k = std::min(static_cast<int>(a / width), cov.sectors - 1);
    ++counts[static_cast<std::size_t>(k)];
  }
  double weight = 0.0;
  for (int c : counts) {
    cov.occupied += c > 0;
    weight += c == 0 ? 1.0 : c == 1 ? 0.2 : c == 2 ? 0.01 : 0.0;
  }
  cov.covered_pct = 100.0 * cov.occupied / cov.sectors;
  cov.gaps_pct = 100.0 * weight / cov.sectors;
  // Widest circular run of empty sectors: walk twice around.
  int run = 0, longest = 0;
  for (int i = 0; i < 2 * cov.sectors; ++i) {
    run = counts[static_cast<std::size_t>(i % cov.sectors)] == 0 ? run + 1 : 0;
    longest = std::max(longest, std::min(run, cov.sectors));
  }
  cov.largest_gap_deg = longest * 360.0 / cov.sectors;
  return cov;
}

Calibration CircleFit::calibration() const {
  Calibration c;
  c.model = CalibrationModel::Circle;
  const auto ax = in_plane_axes(plane);
  c.offset[ax[0]] = centre.x();
  c.offset[ax[1]] = centre.y();
  c.offset_known = {false, false, false};
  c.offset_known[static_cast<std::size_t>(ax[0])] = true;
  c.offset_known[static_cast<std::size_t>(ax[1])] = true;
  c.field_ut = radius_ut;
  return c;
}

CircleFit fit_circle(std::span<const Vec3> points, const CircleFitOptions& options) {
  const char* what = "a circle fit";
  require_finite(points);
  require_samples(points.size(), kCircleMinSamples, what);
  const PointSpread spread = point_spread(points);

  CircleFit fit;
  if (options.plane) {
    fit.plane = *options.plane;
  } else {
    // The rotation axis is the sensor axis closest to the cloud's normal.
    int axis = 0;
    spread.normal.cwiseAbs().maxCoeff(&axis);
    fit.plane = axis == 0 ? RotationPlane::YZ : axis == 1 ? RotationPlane::XZ : RotationPlane::XY;
  }
  const auto ax = in_plane_axes(fit.plane);
  const int normal_axis = rotation_axis(fit.plane);
  require_live_axes(points, (1u << ax[0]) | (1u << ax[1]));

  if (spread.thickness > options.max_thickness) {
    char buf[256];
    std::snprintf(buf, sizeof buf,
                  "%s: the samples are not a planar rotation (thickness %.2f of their spread, limit %.2f); "
                  "use a sphere fit for free rotations",
                  what, spread.thickness, options.max_thickness);
    throw CalibrationError(CalibrationError::Code::NotPlanar, buf);
  }
  fit.axis_tilt_deg = std::acos(std::min(1.0, std::abs(spread.normal[normal_axis]))) * 180.0 / std::numbers::pi;
  if (fit.axis_tilt_deg > options.max_axis_tilt_deg) {
    char buf[256];
    std::snprintf(buf, sizeof buf,
                  "%s: the rotation axis is %.1f deg from sensor axis %c (limit %.1f); the centre would be biased "
                  "by the axial field, so rotate about the sensor axis itself",
                  what, fit.axis_tilt_deg, "xyz"[normal_axis], options.max_axis_tilt_deg);
    throw CalibrationError(CalibrationError::Code::AxisTilted, buf);
  }

  std::vector<Vec2> uv(points.size());
  Vec2 mean = Vec2::Zero();
  double axial = 0.0, axial2 = 0.0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    uv[i] = Vec2(points[i][ax[0]], points[i][ax[1]]);
    mean += uv[i];
    axial += points[i][normal_axis];
  }
  const double n = static_cast<double>(points.size());
  mean /= n;
  axial /= n;
  for (const auto& p : points) axial2 += (p[normal_axis] - axial) * (p[normal_axis] - axial);
  fit.out_of_plane_mean_ut = axial;
  fit.out_of_plane_std_ut = std::sqrt(axial2 / n);

  Eigen::Matrix3d ata = Eigen::Matrix3d::Zero();
  Eigen::Vector3d atb = Eigen::Vector3d::Zero();
  for (const auto& p : uv) {
    const Vec2 d = p - mean;
    const Eigen::Vector3d row(d.x(), d.y(), 1.0);
    ata.noalias() += row * row.transpose();
    atb.noalias() += row * d.squaredNorm();
  }
  const Eigen::Vector3d sol = ata.ldlt().solve(atb);
  const Vec2 c = 0.5 * sol.head<2>();
  const double r2 = sol[2] + c.squaredNorm();
  if (!sol.allFinite() || !(r2 > 0))
    throw CalibrationError(CalibrationError::Code::NotEllipsoid, "a circle fit: no circle passes through the samples");

  Eigen::Vector3d x(mean.x() + c.x(), mean.y() + c.y(), std::sqrt(r2));
  const auto row = [&](std::size_t i, const Eigen::Vector3d& q, double& r, Eigen::Vector3d& g) {
    const Vec2 d = uv[i] - q.head<2>();
    const double nd = std::max(d.norm(), 1e-300);
    r = nd - q[2];
    g << -d / nd, -1.0;
  };
  LmOptions lm = options.lm;
  if (!options.refine) lm.max_iterations = 0;
  const Eigen::Vector3d start = x;
  const auto report = levenberg_marquardt<3>(x, uv.size(), row, lm);
  if (!x.allFinite() || !(x[2] > 0)) x = start;
  fit.centre = x.head<2>();
  fit.radius_ut = x[2];
  fit.lm_iterations = report.iterations;
  const Vec3 se = offset_standard_errors<3>(report.jtj, report.final_cost, uv.size());
  fit.centre_std_ut = se.head<2>();
  fit.samples = points.size();
  fit.rms_residual_ut = std::sqrt(report.final_cost / n);
  fit.fit_error_pct = 100.0 * fit.rms_residual_ut / fit.radius_ut;
  fit.coverage = angular_coverage(uv, fit.centre, options.sectors);
  if (fit.fit_error_pct > options.max_fit_error_pct) {
    char buf[256];
    std::snprintf(buf, sizeof buf,
                  "%s: the %s points do not lie on a circle (fit error %.1f %%, limit %.1f %%); is the sensor "
                  "rotating about one axis, or is an axis stuck?",
                  what, std::string(plane_key(fit.plane)).c_str(), fit.fit_error_pct, options.max_fit_error_pct);
    throw CalibrationError(CalibrationError::Code::NotPlanar, buf);
  }
  return fit;
}

Calibration combine_circle_fits(std::span<const CircleFit> fits) {
  std::array<bool, 3> seen_plane = {false, false, false};
  Vec3 sum = Vec3::Zero();
  Vec3 count = Vec3::Zero();
  for (const auto& f : fits) {
    seen_plane[static_cast<std::size_t>(rotation_axis(f.plane))] = true;
    const auto ax = in_plane_axes(f.plane);
    sum[ax[0]] += f.centre.x();
    sum[ax[1]] += f.centre.y();
    count[ax[0]] += 1;
    count[ax[1]] += 1;
  }
  if (seen_plane[0] + seen_plane[1] + seen_plane[2] < 2)
    throw CalibrationError(CalibrationError::Code::TooFewSamples,
                           "combining planar rotations needs rotations about at least two different sensor axes");
  Calibration c;
  c.model = CalibrationModel::Circle;
  c.offset = sum.cwiseQuotient(count);
  // Each plane: F^2 = R^2 + (axial reading - axial offset)^2, with the axial offset from the others.
  double f2 = 0.0;
  for (const auto& f : fits) {
    const double axial = f.out_of_plane_mean_ut - c.offset[rotation_axis(f.plane)];
    f2 += f.radius_ut * f.radius_ut + axial * axial;
  }
  c.field_ut = std::sqrt(f2 / static_cast<double>(fits.size()));
  return c;
}

}  // namespace lodestone
