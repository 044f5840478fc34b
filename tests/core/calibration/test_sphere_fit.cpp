// Hard-iron sphere fit: the paper's Table II offsets recovered from noisy free rotations, and
// every kind of degenerate input refused rather than answered wrongly.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include <Eigen/Geometry>

#include "calibration/sphere_fit.h"
#include "calibration_test_util.h"

using namespace lodestone;
using lodestone::test::rotation_points;

namespace {

void expect_code(CalibrationError::Code code, auto&& fn) {
  try {
    fn();
    ADD_FAILURE() << "no CalibrationError thrown";
  } catch (const CalibrationError& e) {
    EXPECT_EQ(e.code(), code) << e.what();
    EXPECT_GT(std::string(e.what()).size(), 20u);  // says what is wrong
  }
}

}  // namespace

class SphereFitTableII : public ::testing::TestWithParam<std::tuple<Vec3, std::uint64_t>> {};

TEST_P(SphereFitTableII, RecoversOffsetWithinPointTwoMicrotesla) {
  const auto [offset, seed] = GetParam();
  const auto pts = rotation_points(offset, RotationCoverage::FullSphere, 1000, seed);
  const FitResult f = fit_sphere(pts);
  EXPECT_EQ(f.calibration.model, CalibrationModel::Sphere);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(f.calibration.offset[k], offset[k], 0.2) << "axis " << k;
  EXPECT_NEAR(f.calibration.field_ut, 48.7, 0.2);
  // Radial residual of isotropic 0.5 uT noise is 0.5 uT; the fit error is that as % of 48.7 uT.
  EXPECT_NEAR(f.rms_residual_ut, 0.5, 0.05);
  EXPECT_NEAR(f.fit_error_pct, 100.0 * 0.5 / 48.7, 0.15);
  EXPECT_LT(f.offset_std_ut.maxCoeff(), 0.1);
  EXPECT_TRUE(f.lm_converged);
}

INSTANTIATE_TEST_SUITE_P(PaperSensors, SphereFitTableII,
                         ::testing::Combine(::testing::Values(kShimmerOffsetUt, kSmartphoneOffsetUt),
                                            ::testing::Values(1u, 2u, 3u)));

TEST(SphereFit, HalfSphereStillFindsTheOffset) {
  // Coverage is a quality concern (gaps), not a reason for a wrong centre when the cap is wide.
  const auto pts = rotation_points(kShimmerOffsetUt, RotationCoverage::UpperHalf, 600, 7);
  const FitResult f = fit_sphere(pts);
  EXPECT_LT((f.calibration.offset - kShimmerOffsetUt).norm(), 0.35);
}

TEST(SphereFit, RefinementDoesNotWorsenTheAlgebraicFit) {
  const auto pts = rotation_points(kSmartphoneOffsetUt, RotationCoverage::UpperHalf, 300, 11, Mat3::Identity(), 2.0);
  FitOptions algebraic;
  algebraic.refine = false;
  const FitResult a = fit_sphere(pts, algebraic);
  const FitResult g = fit_sphere(pts);
  EXPECT_LE(g.rms_residual_ut, a.rms_residual_ut + 1e-12);
}

TEST(SphereFit, TooFewSamples) {
  const auto pts = rotation_points(kShimmerOffsetUt, RotationCoverage::FullSphere, 39, 1);
  expect_code(CalibrationError::Code::TooFewSamples, [&] { fit_sphere(pts); });
}

TEST(SphereFit, NaNAndInfinityAreErrors) {
  auto pts = rotation_points(kShimmerOffsetUt, RotationCoverage::FullSphere, 200, 1);
  pts[17].y() = std::numeric_limits<double>::quiet_NaN();
  expect_code(CalibrationError::Code::NonFinite, [&] { fit_sphere(pts); });
  pts[17].y() = 1.0;
  pts[50].z() = std::numeric_limits<double>::infinity();
  expect_code(CalibrationError::Code::NonFinite, [&] { fit_sphere(pts); });
}

TEST(SphereFit, PlanarRotationIsRefused) {
  SyntheticSensor s;
  s.offset = kShimmerOffsetUt;
  RotationOptions o;
  o.coverage = RotationCoverage::Plane;
  o.samples = 400;
  const auto pts = lodestone::test::points_of(synthetic_rotation(s, o));
  expect_code(CalibrationError::Code::Planar, [&] { fit_sphere(pts); });
}

TEST(SphereFit, StuckAxisIsRefused) {
  auto pts = rotation_points(kShimmerOffsetUt, RotationCoverage::FullSphere, 300, 4);
  for (auto& p : pts) p.y() = 7.25;  // register frozen
  expect_code(CalibrationError::Code::StuckAxis, [&] { fit_sphere(pts); });
  // Frozen for most of the log only (stopped updating mid-way) is still caught.
  auto pts2 = rotation_points(kShimmerOffsetUt, RotationCoverage::FullSphere, 300, 5);
  for (std::size_t i = 100; i < pts2.size(); ++i) pts2[i].x() = pts2[100].x();
  expect_code(CalibrationError::Code::StuckAxis, [&] { fit_sphere(pts2); });
}

namespace {
// Orientations within a cap around one axis: the centre is barely constrained along that axis.
std::vector<Vec3> cone(double spread, double noise, int n) {
  std::vector<Vec3> pts;
  std::mt19937_64 rng(3);
  std::normal_distribution<double> g(0, 1);
  const Vec3 field(0, 0, 48.7);
  while (static_cast<int>(pts.size()) < n) {
    const Eigen::Quaterniond q = Eigen::Quaterniond(1.0, spread * g(rng), spread * g(rng), 0.0).normalized();
    pts.push_back(q * field + kShimmerOffsetUt + noise * Vec3(g(rng), g(rng), g(rng)));
  }
  return pts;
}
}  // namespace

TEST(SphereFit, NarrowConeGivesAnErrorOrAnHonestOffset) {
  // A ~6 deg cap, and a ~15 deg cap under 2 uT noise: the offset is not determined -> IllConditioned.
  expect_code(CalibrationError::Code::IllConditioned, [&] { fit_sphere(cone(0.08, 0.5, 150)); });
  expect_code(CalibrationError::Code::IllConditioned, [&] { fit_sphere(cone(0.13, 2.0, 150)); });
  // A ~15 deg cap at 0.5 uT: answered, with the weak axis' larger standard error, and right within it.
  const FitResult f = fit_sphere(cone(0.13, 0.5, 150));
  EXPECT_GT(f.offset_std_ut.z(), 2.0 * f.offset_std_ut.x());
  for (int k = 0; k < 3; ++k)
    EXPECT_LT(std::abs(f.calibration.offset[k] - kShimmerOffsetUt[k]), 3.0 * f.offset_std_ut[k] + 0.05) << k;
}
