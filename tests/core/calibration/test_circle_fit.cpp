// Planar rotations (the paper's x'y' rotation, Figures 2-3): in-plane offsets, the out-of-plane
// reading, angular coverage, the three-plane combination, and refusals.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "calibration/calibration_error.h"
#include "calibration/circle_fit.h"
#include "calibration_test_util.h"

using namespace lodestone;
using lodestone::test::points_of;

namespace {

CircleFitOptions in_plane(RotationPlane p) {
  CircleFitOptions o;
  o.plane = p;
  return o;
}

std::vector<Vec3> planar(const Vec3& offset, RotationPlane plane, int n, std::uint64_t seed) {
  SyntheticSensor s;
  s.offset = offset;
  RotationOptions o;
  o.coverage = RotationCoverage::Plane;
  o.plane = plane;
  o.samples = n;
  o.seed = seed;
  return points_of(synthetic_rotation(s, o));
}

}  // namespace

TEST(CircleFit, RecoversTheInPlaneOffsetOfBothPaperSensors) {
  const Vec3 field = DemoField::earth_field();
  for (const Vec3& v : {kShimmerOffsetUt, kSmartphoneOffsetUt}) {
    const CircleFit f = fit_circle(planar(v, RotationPlane::XY, 360, 2));
    EXPECT_EQ(f.plane, RotationPlane::XY);  // detected
    EXPECT_NEAR(f.centre.x(), v.x(), 0.2);
    EXPECT_NEAR(f.centre.y(), v.y(), 0.2);
    // Rotating about a vertical z' sees the horizontal field as radius; z' reads the vertical + its offset.
    EXPECT_NEAR(f.radius_ut, std::hypot(field.x(), field.y()), 0.2);
    EXPECT_NEAR(f.out_of_plane_mean_ut, field.z() + v.z(), 0.1);
    EXPECT_LT(f.axis_tilt_deg, 3.0);
    EXPECT_DOUBLE_EQ(f.coverage.covered_pct, 100.0);
    const Calibration c = f.calibration();
    EXPECT_FALSE(c.offset_known[2]);
    EXPECT_DOUBLE_EQ(c.offset.z(), 0.0);
  }
}

TEST(CircleFit, OtherPlanesAndCombination) {
  const Vec3 v = kShimmerOffsetUt;
  std::vector<CircleFit> fits;
  for (auto plane : {RotationPlane::XY, RotationPlane::XZ, RotationPlane::YZ}) {
    fits.push_back(fit_circle(planar(v, plane, 300, 5)));
    EXPECT_EQ(fits.back().plane, plane);
  }
  const Calibration c = combine_circle_fits(fits);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(c.offset[k], v[k], 0.2);
  EXPECT_NEAR(c.field_ut, 48.7, 0.3);
  EXPECT_THROW(combine_circle_fits(std::span(fits.data(), 1)), CalibrationError);
}

TEST(CircleFit, HalfTurnCoverageIsReported) {
  auto pts = planar(kSmartphoneOffsetUt, RotationPlane::XY, 400, 3);
  pts.resize(200);  // the sweep is sequential: half the samples are half a turn
  const CircleFit f = fit_circle(pts, in_plane(RotationPlane::XY));
  EXPECT_NEAR(f.coverage.covered_pct, 50.0, 3.0);
  EXPECT_NEAR(f.coverage.largest_gap_deg, 180.0, 10.0);
  EXPECT_GT(f.coverage.gaps_pct, 45.0);
  EXPECT_NEAR(f.centre.x(), kSmartphoneOffsetUt.x(), 0.4);  // a half circle still pins the centre
}

TEST(CircleFit, AngularCoverageWeights) {
  // 36 sectors: 2 with one sample, 1 with two, 3 with three; the rest empty.
  std::vector<Vec2> p;
  const auto at = [&](int sector, int count) {
    const double a = (sector + 0.5) * 10.0 * std::numbers::pi / 180.0;
    for (int i = 0; i < count; ++i) p.emplace_back(std::cos(a), std::sin(a));
  };
  at(0, 1); at(1, 1); at(2, 2); at(3, 3); at(4, 3); at(5, 3);
  const AngularCoverage c = angular_coverage(p, Vec2::Zero(), 36);
  EXPECT_EQ(c.occupied, 6);
  EXPECT_NEAR(c.gaps_pct, 100.0 * (30 * 1.0 + 2 * 0.2 + 0.01) / 36.0, 1e-9);
  EXPECT_NEAR(c.largest_gap_deg, 300.0, 1e-9);
}

TEST(CircleFit, RefusesFreeRotationsTiltedAxesAndBadInput) {
  const auto sphere = lodestone::test::rotation_points(kShimmerOffsetUt, RotationCoverage::FullSphere, 300, 1);
  try {
    fit_circle(sphere);
    ADD_FAILURE();
  } catch (const CalibrationError& e) {
    EXPECT_EQ(e.code(), CalibrationError::Code::NotPlanar);
  }
  // Rotation about an axis 20 deg off z': the XY centre would be off by ~15 uT.
  auto pts = planar(Vec3::Zero(), RotationPlane::XY, 300, 1);
  const Eigen::Matrix3d tilt = Eigen::AngleAxisd(20.0 * std::numbers::pi / 180.0, Vec3::UnitX()).toRotationMatrix();
  for (auto& p : pts) p = tilt * p + kShimmerOffsetUt;
  try {
    fit_circle(pts);
    ADD_FAILURE();
  } catch (const CalibrationError& e) {
    EXPECT_EQ(e.code(), CalibrationError::Code::AxisTilted) << e.what();
  }
  auto few = planar(kShimmerOffsetUt, RotationPlane::XY, 29, 1);
  EXPECT_THROW(fit_circle(few), CalibrationError);
  auto nan = planar(kShimmerOffsetUt, RotationPlane::XY, 100, 1);
  nan[3].x() = std::nan("");
  EXPECT_THROW(fit_circle(nan), CalibrationError);
  auto stuck = planar(kShimmerOffsetUt, RotationPlane::XY, 100, 1);
  for (auto& p : stuck) p.x() = 15.0;
  EXPECT_THROW(fit_circle(stuck, in_plane(RotationPlane::XY)), CalibrationError);
}
