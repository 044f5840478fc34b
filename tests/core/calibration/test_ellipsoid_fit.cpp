// Soft-iron fits: a known symmetric soft-iron matrix recovered within 2 % (full and axis-aligned),
// the hard-iron offset still within 0.2 uT under soft iron, and refusals of non-ellipsoids.
#include <gtest/gtest.h>

#include <cmath>

#include "calibration/ellipsoid_fit.h"
#include "calibration/sphere_fit.h"
#include "calibration_test_util.h"

using namespace lodestone;
using lodestone::test::rotation_points;

namespace {

// A plausible soft iron: 10 % scale differences and a few % cross-coupling, symmetric positive definite.
Mat3 soft_iron() {
  Mat3 w;
  w << 1.10, 0.06, -0.04,
       0.06, 0.93, 0.05,
      -0.04, 0.05, 0.98;
  return w;
}

// The correction the fit should find: W^-1 with det 1 (the fit cannot separate gain from field).
Mat3 expected_correction(const Mat3& w) {
  const Mat3 inv = w.inverse();
  return inv / std::cbrt(inv.determinant());
}

double relative_error(const Mat3& got, const Mat3& want) { return (got - want).norm() / want.norm(); }

}  // namespace

TEST(EllipsoidFit, RecoversASoftIronMatrixWithinTwoPercent) {
  const Mat3 w = soft_iron();
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    const auto pts = rotation_points(kShimmerOffsetUt, RotationCoverage::FullSphere, 1000, seed, w);
    const FitResult f = fit_ellipsoid(pts);
    EXPECT_EQ(f.calibration.model, CalibrationModel::Ellipsoid);
    const Mat3 want = expected_correction(w);
    EXPECT_LT(relative_error(f.calibration.matrix, want), 0.02) << "seed " << seed << "\n" << f.calibration.matrix;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) EXPECT_NEAR(f.calibration.matrix(i, j), want(i, j), 0.02);
    EXPECT_NEAR(f.calibration.matrix.determinant(), 1.0, 1e-9);
    EXPECT_TRUE(f.calibration.matrix.isApprox(f.calibration.matrix.transpose(), 1e-12));
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(f.calibration.offset[k], kShimmerOffsetUt[k], 0.2);
    EXPECT_NEAR(f.calibration.field_ut, 48.7 * std::cbrt(w.determinant()), 0.3);
    EXPECT_NEAR(f.rms_residual_ut, 0.5, 0.06);
  }
}

TEST(EllipsoidFit, SphereFitIsBiasedUnderSoftIronButTheEllipsoidIsNot) {
  Mat3 w = soft_iron();
  w(0, 0) = 1.25;  // strong enough to matter
  const auto pts = rotation_points(kSmartphoneOffsetUt, RotationCoverage::FullSphere, 1000, 9, w);
  const FitResult sphere = fit_sphere(pts);
  const FitResult ellipsoid = fit_ellipsoid(pts);
  EXPECT_GT(sphere.fit_error_pct, 3.0 * ellipsoid.fit_error_pct);
  EXPECT_LT((ellipsoid.calibration.offset - kSmartphoneOffsetUt).norm(), 0.2);
}

TEST(EllipsoidFit, RefinementIsCloserToTheTruthUnderHeavyNoise) {
  // The algebraic fit's shape is biased under noise (Vasconcelos et al. 2011); the geometric refinement is not.
  const Mat3 want = expected_correction(soft_iron());
  double offset_alg = 0, offset_geo = 0, matrix_alg = 0, matrix_geo = 0;
  FitOptions geometric;
  geometric.max_offset_std_ut = 5.0;  // 4 uT noise: this test is about accuracy, not the guard
  FitOptions algebraic = geometric;
  algebraic.refine = false;
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    const auto pts = rotation_points(kShimmerOffsetUt, RotationCoverage::FullSphere, 300, seed, soft_iron(), 4.0);
    const FitResult a = fit_ellipsoid(pts, algebraic);
    const FitResult g = fit_ellipsoid(pts, geometric);
    EXPECT_GT(g.lm_iterations, 0);
    offset_alg += (a.calibration.offset - kShimmerOffsetUt).norm();
    offset_geo += (g.calibration.offset - kShimmerOffsetUt).norm();
    matrix_alg += relative_error(a.calibration.matrix, want);
    matrix_geo += relative_error(g.calibration.matrix, want);
  }
  // Measured: matrix error 2.1 % -> 1.5 %; the offset of a full sphere is unbiased either way (0.70 / 0.74 uT).
  EXPECT_LT(matrix_geo, 0.85 * matrix_alg);
  EXPECT_LT(offset_geo, 1.15 * offset_alg);
}

TEST(AxisEllipsoidFit, RecoversDiagonalSoftIron) {
  const Mat3 w = Vec3(1.12, 0.91, 1.0).asDiagonal();
  const auto pts = rotation_points(kSmartphoneOffsetUt, RotationCoverage::FullSphere, 800, 4, w);
  const FitResult f = fit_axis_ellipsoid(pts);
  EXPECT_EQ(f.calibration.model, CalibrationModel::AxisEllipsoid);
  EXPECT_LT(relative_error(f.calibration.matrix, expected_correction(w)), 0.02) << f.calibration.matrix;
  EXPECT_DOUBLE_EQ(f.calibration.matrix(0, 1), 0.0);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(f.calibration.offset[k], kSmartphoneOffsetUt[k], 0.2);
}

TEST(EllipsoidFit, MinimumSampleCounts) {
  const auto pts149 = rotation_points(kShimmerOffsetUt, RotationCoverage::FullSphere, 149, 1);
  EXPECT_THROW(fit_ellipsoid(pts149), CalibrationError);
  EXPECT_NO_THROW(fit_axis_ellipsoid(pts149));
  const auto pts99 = rotation_points(kShimmerOffsetUt, RotationCoverage::FullSphere, 99, 1);
  try {
    fit_axis_ellipsoid(pts99);
    ADD_FAILURE();
  } catch (const CalibrationError& e) {
    EXPECT_EQ(e.code(), CalibrationError::Code::TooFewSamples);
  }
}

TEST(EllipsoidFit, HyperboloidIsNotAnEllipsoid) {
  // Points on x^2 + y^2 - z^2 = 1 (one sheet), offset: no ellipsoid fits them.
  std::vector<Vec3> pts;
  for (int i = 0; i < 400; ++i) {
    const double u = -1.5 + 3.0 * (i % 20) / 19.0, a = 0.31 * i;
    pts.push_back(30.0 * Vec3(std::cosh(u) * std::cos(a), std::cosh(u) * std::sin(a), std::sinh(u)) + kShimmerOffsetUt);
  }
  EXPECT_THROW(fit_axis_ellipsoid(pts), CalibrationError);
  try {
    fit_ellipsoid(pts);
    ADD_FAILURE() << "an ellipsoid through a hyperboloid";
  } catch (const CalibrationError& e) {
    EXPECT_TRUE(e.code() == CalibrationError::Code::NotEllipsoid || e.code() == CalibrationError::Code::IllConditioned)
        << e.what();
  }
}
