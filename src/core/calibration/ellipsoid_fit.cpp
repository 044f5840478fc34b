// Algebraic ellipsoid fits (7 and 10 parameters) and their geometric refinement with residual
// |M (b - V)| - 1, where M = W^-1 / B carries the field strength in its determinant.
#include "calibration/ellipsoid_fit.h"

#include <cmath>
#include <cstdio>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include "calibration/sample_checks.h"

namespace lodestone {

namespace {

using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat6 = Eigen::Matrix<double, 6, 6>;
using Vec7 = Eigen::Matrix<double, 7, 1>;
using Mat7 = Eigen::Matrix<double, 7, 7>;
using Vec9 = Eigen::Matrix<double, 9, 1>;
using Vec10 = Eigen::Matrix<double, 10, 1>;
using Mat10 = Eigen::Matrix<double, 10, 10>;

// Points relative to their mean and divided by their RMS radius: the quadric coefficients then
// have comparable sizes whatever the offset and the sensor's units.
struct Normalisation {
  Vec3 centre = Vec3::Zero();
  double scale = 1.0;
  Vec3 operator()(const Vec3& p) const { return (p - centre) / scale; }
};

Normalisation normalisation(std::span<const Vec3> points, const Vec3& mean) {
  double ss = 0.0;
  for (const auto& p : points) ss += (p - mean).squaredNorm();
  return {mean, std::sqrt(ss / static_cast<double>(points.size()))};
}

[[noreturn]] void not_an_ellipsoid(const char* what, const char* detail) {
  char buf[256];
  std::snprintf(buf, sizeof buf, "%s: %s; the samples do not describe a closed ellipsoid", what, detail);
  throw CalibrationError(CalibrationError::Code::NotEllipsoid, buf);
}

// From the quadric x^T A x + 2 u^T x + d = 0 (normalised coordinates) to V, M (det 1) and B.
Calibration from_quadric(const Mat3& a, const Vec3& u, double d, const Normalisation& norm, CalibrationModel model,
                         const char* what) {
  const Eigen::FullPivLU<Mat3> lu(a);
  if (!lu.isInvertible()) not_an_ellipsoid(what, "singular quadric");
  const Vec3 x0 = -lu.solve(u);
  const double g = x0.dot(a * x0) - d;
  if (!std::isfinite(g) || g == 0.0) not_an_ellipsoid(what, "degenerate quadric");
  const Mat3 q = a / g;  // (x - x0)^T q (x - x0) = 1
  Eigen::SelfAdjointEigenSolver<Mat3> eig(q);
  const Vec3 ev = eig.eigenvalues();
  if (!(ev.minCoeff() > 0)) not_an_ellipsoid(what, "the quadric is not positive definite");
  const double radius = std::pow(ev.prod(), -1.0 / 6.0);  // q = A_n / B^2 with det A_n = 1
  Calibration c;
  c.model = model;
  c.offset = norm.centre + norm.scale * x0;
  c.field_ut = norm.scale * radius;
  c.matrix = eig.eigenvectors() * (ev * radius * radius).cwiseSqrt().asDiagonal() * eig.eigenvectors().transpose();
  return c;
}

Mat3 symmetric(const Vec6& m) {  // (m00, m11, m22, m12, m02, m01)
  Mat3 s;
  s << m[0], m[5], m[4], m[5], m[1], m[3], m[4], m[3], m[2];
  return s;
}

// k J - I^2 as v1^T C v1 for v1 = (a, b, c, f, g, h), k = 4 (Li & Griffiths 2004, eq. 7).
Mat6 constraint_matrix() {
  constexpr double k = 4.0;
  Mat6 c = Mat6::Zero();
  c.topLeftCorner<3, 3>().setConstant(k / 2.0 - 1.0);
  c.diagonal() << -1, -1, -1, -k, -k, -k;
  return c;
}

}  // namespace

FitResult fit_axis_ellipsoid(std::span<const Vec3> points, const FitOptions& options) {
  const char* what = "an axis-aligned ellipsoid fit";
  const PointSpread spread = require_surface_input(points, kAxisEllipsoidMinSamples, what, options.min_thickness);
  const Normalisation norm = normalisation(points, spread.mean);
  Mat7 s = Mat7::Zero();
  for (const auto& p : points) {
    const Vec3 x = norm(p);
    Vec7 row;
    row << x.x() * x.x(), x.y() * x.y(), x.z() * x.z(), 2 * x.x(), 2 * x.y(), 2 * x.z(), 1.0;
    s.noalias() += row * row.transpose();
  }
  Eigen::SelfAdjointEigenSolver<Mat7> eig(s);
  Vec7 v = eig.eigenvectors().col(0);
  if (v[0] < 0) v = -v;
  if (!(v[0] > 0 && v[1] > 0 && v[2] > 0)) not_an_ellipsoid(what, "the diagonal terms differ in sign");
  FitResult fit;
  fit.calibration = from_quadric(Vec3(v[0], v[1], v[2]).asDiagonal(), v.segment<3>(3), v[6], norm,
                                 CalibrationModel::AxisEllipsoid, what);

  // Refinement over (V, diag(M / B)); the diagonal stays diagonal by construction.
  Vec6 x;
  x << fit.calibration.offset, fit.calibration.matrix.diagonal() / fit.calibration.field_ut;
  const auto row = [&](std::size_t i, const Vec6& q, double& r, Vec6& g) {
    const Vec3 d = points[i] - q.head<3>();
    const Vec3 u = q.tail<3>().cwiseProduct(d);
    const double nu = std::max(u.norm(), 1e-300);
    const Vec3 n = u / nu;
    r = nu - 1.0;
    g << -q.tail<3>().cwiseProduct(n), n.cwiseProduct(d);
  };
  LmOptions lm = options.lm;
  if (!options.refine) lm.max_iterations = 0;
  const auto report = levenberg_marquardt<6>(x, points.size(), row, lm);
  if (x.allFinite() && x.tail<3>().minCoeff() > 0) {
    const double b = std::pow(x.tail<3>().prod(), -1.0 / 3.0);
    fit.calibration.offset = x.head<3>();
    fit.calibration.field_ut = b;
    fit.calibration.matrix = (x.tail<3>() * b).asDiagonal();
  }
  fit.lm_iterations = report.iterations;
  fit.lm_converged = report.converged;
  fit.offset_std_ut = offset_standard_errors<6>(report.jtj, report.final_cost, points.size());
  fill_residuals(points, fit);
  require_determined_offset(fit, options, what);
  return fit;
}

FitResult fit_ellipsoid(std::span<const Vec3> points, const FitOptions& options) {
  const char* what = "an ellipsoid fit";
  const PointSpread spread = require_surface_input(points, kEllipsoidMinSamples, what, options.min_thickness);
  const Normalisation norm = normalisation(points, spread.mean);
  Mat10 s = Mat10::Zero();
  for (const auto& p : points) {
    const Vec3 x = norm(p);
    Vec10 row;
    row << x.x() * x.x(), x.y() * x.y(), x.z() * x.z(), 2 * x.y() * x.z(), 2 * x.x() * x.z(), 2 * x.x() * x.y(),
        2 * x.x(), 2 * x.y(), 2 * x.z(), 1.0;
    s.selfadjointView<Eigen::Lower>().rankUpdate(row);
  }
  s = s.selfadjointView<Eigen::Lower>();
  const Mat6 s11 = s.topLeftCorner<6, 6>();
  const Eigen::Matrix<double, 6, 4> s12 = s.topRightCorner<6, 4>();
  const Eigen::Matrix4d s22 = s.bottomRightCorner<4, 4>();
  const Eigen::LDLT<Eigen::Matrix4d> s22_ldlt(s22);
  if (s22_ldlt.info() != Eigen::Success || !(s22_ldlt.vectorD().minCoeff() > 0))
    not_an_ellipsoid(what, "singular linear block");
  const Eigen::Matrix<double, 4, 6> t = s22_ldlt.solve(s12.transpose());  // v2 = -t v1
  const Mat6 reduced = s11 - s12 * t;
  // M v1 = lambda C v1. C has one positive eigenvalue and M is positive semi-definite, so C^-1 M has
  // exactly one positive eigenvalue (Li & Griffiths' theorem); its eigenvector satisfies the constraint.
  static const Mat6 c = constraint_matrix();
  static const Mat6 c_inv = c.inverse();
  Eigen::EigenSolver<Mat6> eig(c_inv * reduced);
  if (eig.info() != Eigen::Success) not_an_ellipsoid(what, "eigen decomposition failed");
  int best = 0;
  for (int k = 1; k < 6; ++k)
    if (eig.eigenvalues()[k].real() > eig.eigenvalues()[best].real()) best = k;
  Vec6 v1 = eig.eigenvectors().col(best).real();
  if (!(v1.dot(c * v1) > 0)) not_an_ellipsoid(what, "no solution satisfies the ellipsoid constraint");
  const Eigen::Vector4d v2 = -t * v1;
  Mat3 a;
  a << v1[0], v1[5], v1[4], v1[5], v1[1], v1[3], v1[4], v1[3], v1[2];
  FitResult fit;
  fit.calibration = from_quadric(a, v2.head<3>(), v2[3], norm, CalibrationModel::Ellipsoid, what);

  // Refinement over (V, upper triangle of M / B).
  Vec9 x;
  {
    const Mat3 m = fit.calibration.matrix / fit.calibration.field_ut;
    x << fit.calibration.offset, m(0, 0), m(1, 1), m(2, 2), m(1, 2), m(0, 2), m(0, 1);
  }
  const auto row = [&](std::size_t i, const Vec9& q, double& r, Vec9& g) {
    const Mat3 m = symmetric(q.tail<6>());
    const Vec3 d = points[i] - q.head<3>();
    const Vec3 u = m * d;
    const double nu = std::max(u.norm(), 1e-300);
    const Vec3 n = u / nu;
    r = nu - 1.0;
    g.head<3>() = -(m * n);
    g.tail<6>() << n[0] * d[0], n[1] * d[1], n[2] * d[2], n[1] * d[2] + n[2] * d[1], n[0] * d[2] + n[2] * d[0],
        n[0] * d[1] + n[1] * d[0];
  };
  LmOptions lm = options.lm;
  if (!options.refine) lm.max_iterations = 0;
  const auto report = levenberg_marquardt<9>(x, points.size(), row, lm);
  if (x.allFinite()) {
    const Mat3 m = symmetric(x.tail<6>());
    Eigen::SelfAdjointEigenSolver<Mat3> meig(m);
    if (meig.eigenvalues().minCoeff() > 0) {
      const double b = std::pow(meig.eigenvalues().prod(), -1.0 / 3.0);
      fit.calibration.offset = x.head<3>();
      fit.calibration.field_ut = b;
      fit.calibration.matrix = m * b;
    }
  }
  fit.lm_iterations = report.iterations;
  fit.lm_converged = report.converged;
  fit.offset_std_ut = offset_standard_errors<9>(report.jtj, report.final_cost, points.size());
  fill_residuals(points, fit);
  require_determined_offset(fit, options, what);
  return fit;
}

}  // namespace lodestone
