// What every surface fit (sphere, axis-aligned and full ellipsoid) returns, the options they share,
// and the geometric residual statistics that make fits of different models comparable.
#pragma once

#include <cmath>
#include <cstddef>
#include <limits>
#include <span>
#include <string_view>

#include <Eigen/LU>

#include "calibration/calibration.h"
#include "calibration/calibration_error.h"
#include "calibration/levenberg_marquardt.h"

namespace lodestone {

struct FitOptions {
  bool refine = true;  // geometric Levenberg-Marquardt after the algebraic fit (Vasconcelos et al. 2011, notes A3)
  LmOptions lm;
  // ours: a planar rotation with 0.5 uT noise on a 20 uT circle is ~0.04, a half sphere ~0.5.
  double min_thickness = 0.15;
  // ours: twice the sensor noise of Table III; a larger standard error means the rotation did not
  // pin the offset down (e.g. a narrow cone), and no offset is better than a wrong one.
  double max_offset_std_ut = 1.0;
};

struct FitResult {
  Calibration calibration;
  double rms_residual_ut = 0.0;   // RMS of |matrix (x - V)| - field over the samples
  double max_residual_ut = 0.0;
  // 100 * rms_residual / field: the geometric residual as % of the field. MotionCal's algebraic
  // errors (AN4246) are floored at 12 % / 7.5 % to steer its solver choice, which would make a good
  // hard-iron fit fail the < 5 % rule; the geometric one means the same thing for every model.
  double fit_error_pct = 0.0;
  Vec3 offset_std_ut = Vec3::Zero();  // 1-sigma of V from the residual variance and J^T J
  int lm_iterations = 0;
  bool lm_converged = false;
  std::size_t samples = 0;
};

// Residual statistics of a calibration over raw points (fills the rms/max/fit-error fields).
void fill_residuals(std::span<const Vec3> points, FitResult& fit);
// Throws IllConditioned when a component of fit.offset_std_ut exceeds options.max_offset_std_ut.
void require_determined_offset(const FitResult& fit, const FitOptions& options, std::string_view what);

// 1-sigma standard errors of the first three parameters (the offset) from J^T J at the solution
// and the residual variance cost / (n - p). Infinite when J^T J is singular.
template <int P>
Vec3 offset_standard_errors(const Eigen::Matrix<double, P, P>& jtj, double cost, std::size_t n) {
  const double dof = static_cast<double>(n) - P;
  if (dof <= 0) return Vec3::Constant(std::numeric_limits<double>::infinity());
  const double var = cost / dof;
  Eigen::FullPivLU<Eigen::Matrix<double, P, P>> lu(jtj);
  if (!lu.isInvertible()) return Vec3::Constant(std::numeric_limits<double>::infinity());
  const Eigen::Matrix<double, P, P> cov = lu.inverse() * var;
  Vec3 s;
  for (int k = 0; k < 3; ++k) s[k] = cov(k, k) > 0 ? std::sqrt(cov(k, k)) : std::numeric_limits<double>::infinity();
  return s;
}

}  // namespace lodestone
