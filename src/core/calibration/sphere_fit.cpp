// The 4-parameter hard-iron fit: |b|^2 = 2 b.V + (B^2 - |V|^2) solved linearly (AN4246), refined
// geometrically with residual |b - V| - B.
#include "calibration/sphere_fit.h"

#include <cstdio>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include "calibration/sample_checks.h"

namespace lodestone {

FitResult fit_sphere(std::span<const Vec3> points, const FitOptions& options) {
  const PointSpread spread = require_surface_input(points, kSphereMinSamples, "a sphere fit", options.min_thickness);
  // Centre on the mean so the normal equations stay well conditioned for any offset size.
  const Vec3 c = spread.mean;
  Eigen::Matrix4d ata = Eigen::Matrix4d::Zero();
  Eigen::Vector4d atb = Eigen::Vector4d::Zero();
  for (const auto& p : points) {
    const Vec3 d = p - c;
    const Eigen::Vector4d row(d.x(), d.y(), d.z(), 1.0);
    ata.noalias() += row * row.transpose();
    atb.noalias() += row * d.squaredNorm();
  }
  const Eigen::Vector4d sol = ata.ldlt().solve(atb);
  const Vec3 centre = 0.5 * sol.head<3>();
  const double r2 = sol[3] + centre.squaredNorm();
  if (!sol.allFinite() || !(r2 > 0))
    throw CalibrationError(CalibrationError::Code::NotEllipsoid, "a sphere fit: no sphere passes through the samples");

  FitResult fit;
  fit.calibration.model = CalibrationModel::Sphere;
  fit.calibration.offset = c + centre;
  fit.calibration.field_ut = std::sqrt(r2);

  Eigen::Vector4d x;
  x << fit.calibration.offset, fit.calibration.field_ut;
  const auto row = [&](std::size_t i, const Eigen::Vector4d& q, double& r, Eigen::Vector4d& g) {
    const Vec3 d = points[i] - q.head<3>();
    const double nd = std::max(d.norm(), 1e-300);
    r = nd - q[3];
    g << -d / nd, -1.0;
  };
  LmOptions lm = options.lm;
  if (!options.refine) lm.max_iterations = 0;  // one pass still yields J^T J for the standard errors
  const auto report = levenberg_marquardt<4>(x, points.size(), row, lm);
  if (x.allFinite() && x[3] > 0) {
    fit.calibration.offset = x.head<3>();
    fit.calibration.field_ut = x[3];
  }
  fit.lm_iterations = report.iterations;
  fit.lm_converged = report.converged;
  fit.offset_std_ut = offset_standard_errors<4>(report.jtj, report.final_cost, points.size());
  fill_residuals(points, fit);
  require_determined_offset(fit, options, "a sphere fit");
  return fit;
}

}  // namespace lodestone
