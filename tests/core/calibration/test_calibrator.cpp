// The one-call calibration: model selection with reasons, the paper's Table III equivalence of
// two sensors after hard-iron calibration, and errors instead of wrong offsets.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "calibration/apply_calibration.h"
#include "calibration/calibrator.h"
#include "calibration_test_util.h"

using namespace lodestone;

namespace {

std::vector<RawSample> rotation(const Vec3& offset, RotationCoverage coverage, int n, std::uint64_t seed,
                                const Mat3& w = Mat3::Identity()) {
  SyntheticSensor s;
  s.offset = offset;
  s.soft_iron = w;
  RotationOptions o;
  o.coverage = coverage;
  o.samples = n;
  o.seed = seed;
  return synthetic_rotation(s, o);
}

Vec3 mean_mag(const std::vector<RawSample>& samples, const Calibration* c) {
  Vec3 m = Vec3::Zero();
  for (const auto& s : samples) m += c ? apply_calibration(*c, s.mag) : s.mag;
  return m / static_cast<double>(samples.size());
}

}  // namespace

TEST(Calibrator, AutoPicksSphereForAPureHardIronRotation) {
  const auto samples = rotation(kShimmerOffsetUt, RotationCoverage::FullSphere, 1000, 1);
  const CalibrationResult r = calibrate(samples);
  EXPECT_EQ(r.calibration.model, CalibrationModel::Sphere) << r.reason;
  EXPECT_NE(r.reason.find("sphere"), std::string::npos);
  EXPECT_EQ(r.candidates.size(), 3u);  // sphere, and both ellipsoids tried and rejected
  EXPECT_TRUE(r.accepted) << (r.shortfalls.empty() ? "" : r.shortfalls.front());
  EXPECT_LT((r.calibration.offset - kShimmerOffsetUt).norm(), 0.2);
  EXPECT_EQ(r.samples, 1000u);
}

TEST(Calibrator, AutoPicksTheEllipsoidOnlyWhenItClearlyWins) {
  Mat3 w;
  w << 1.15, 0.08, 0.0, 0.08, 0.90, 0.03, 0.0, 0.03, 1.0;
  const auto samples = rotation(kSmartphoneOffsetUt, RotationCoverage::FullSphere, 1000, 2, w);
  const CalibrationResult r = calibrate(samples);
  EXPECT_EQ(r.calibration.model, CalibrationModel::Ellipsoid) << r.reason;
  EXPECT_NE(r.reason.find("ellipsoid"), std::string::npos);
  EXPECT_LT((r.calibration.offset - kSmartphoneOffsetUt).norm(), 0.2);
  // Same soft iron but only half the sphere covered: no ellipsoid fitted to a hemisphere.
  const auto half = rotation(kSmartphoneOffsetUt, RotationCoverage::UpperHalf, 1000, 2, w);
  const CalibrationResult rh = calibrate(half);
  EXPECT_EQ(rh.calibration.model, CalibrationModel::Sphere) << rh.reason;
  EXPECT_NE(rh.reason.find("gaps"), std::string::npos) << rh.reason;
  EXPECT_FALSE(rh.accepted);
  // Too few samples for the ellipsoids: sphere, and the reason says so.
  const auto few = rotation(kSmartphoneOffsetUt, RotationCoverage::FullSphere, 90, 2, w);
  const CalibrationResult rf = calibrate(few);
  EXPECT_EQ(rf.calibration.model, CalibrationModel::Sphere);
  EXPECT_NE(rf.reason.find("samples"), std::string::npos) << rf.reason;
}

TEST(Calibrator, AutoPicksACircleForAPlanarRotation) {
  const auto samples = rotation(kShimmerOffsetUt, RotationCoverage::Plane, 360, 3);
  const CalibrationResult r = calibrate(samples);
  ASSERT_EQ(r.calibration.model, CalibrationModel::Circle) << r.reason;
  ASSERT_TRUE(r.circle);
  EXPECT_NE(r.reason.find("plane"), std::string::npos);
  EXPECT_NEAR(r.calibration.offset.x(), kShimmerOffsetUt.x(), 0.2);
  EXPECT_NEAR(r.calibration.offset.y(), kShimmerOffsetUt.y(), 0.2);
  EXPECT_EQ(r.quality.coverage, CoverageKind::Circle);
  EXPECT_FALSE(r.quality.field_checked);  // a 19.5 uT horizontal radius is no total field
  EXPECT_TRUE(r.accepted) << (r.shortfalls.empty() ? "" : r.shortfalls.front());
  // A requested sphere on the same data is refused, not answered.
  CalibrationParams p;
  p.model = ModelChoice::Sphere;
  const CalibrationAttempt a = try_calibrate(samples, p);
  EXPECT_FALSE(a);
  EXPECT_EQ(a.code, CalibrationError::Code::Planar);
  EXPECT_NE(a.error.find("plane"), std::string::npos);
}

TEST(Calibrator, TableIIIEquivalenceAfterCalibration) {
  // Paper Table III: two sensors with Table II offsets at the same spot agree after hard-iron
  // compensation. Both lie flat with x' north on the desk of the demo site's field.
  const Vec3 field = DemoField::earth_field() + Vec3(-0.4, -2.3, -1.0);  // a little indoor distortion
  const Eigen::Quaterniond on_desk(Eigen::AngleAxisd(std::numbers::pi / 2, Vec3::UnitZ()));  // x' to north
  SyntheticSensor shimmer, phone;
  shimmer.offset = kShimmerOffsetUt;
  phone.offset = kSmartphoneOffsetUt;
  const auto cal_s = calibrate(rotation(shimmer.offset, RotationCoverage::FullSphere, 800, 11));
  const auto cal_p = calibrate(rotation(phone.offset, RotationCoverage::FullSphere, 800, 12));
  const auto at_spot_s = synthetic_static(shimmer, on_desk, field, 200, 21);
  const auto at_spot_p = synthetic_static(phone, on_desk, field, 200, 22);
  const Vec3 raw_s = mean_mag(at_spot_s, nullptr), raw_p = mean_mag(at_spot_p, nullptr);
  EXPECT_GT((raw_s - raw_p).cwiseAbs().maxCoeff(), 10.0);  // before: up to ~16 uT apart, as Table I
  const Vec3 after_s = mean_mag(at_spot_s, &cal_s.calibration), after_p = mean_mag(at_spot_p, &cal_p.calibration);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(after_s[k], after_p[k], 1.5) << "component " << k;
  EXPECT_NEAR(after_s.norm(), after_p.norm(), 1.5);
  // And both agree with the truth at the spot.
  const Vec3 truth = on_desk.conjugate() * field;
  EXPECT_LT((after_s - truth).norm(), 0.5);
}

TEST(Calibrator, DegenerateInputsGiveErrorsNeverOffsets) {
  using C = CalibrationError::Code;
  const auto expect_error = [](const std::vector<RawSample>& s, CalibrationParams p, C code) {
    const CalibrationAttempt a = try_calibrate(s, p);
    EXPECT_FALSE(a) << "got an offset " << (a ? Vec3(a.result->calibration.offset) : Vec3::Zero()).transpose();
    EXPECT_EQ(a.code, code) << a.error;
    EXPECT_FALSE(a.error.empty());
  };
  CalibrationParams automatic;
  expect_error(rotation(kShimmerOffsetUt, RotationCoverage::FullSphere, 20, 1), automatic, C::TooFewSamples);
  expect_error(rotation(kShimmerOffsetUt, RotationCoverage::FullSphere, 35, 1), automatic, C::TooFewSamples);
  CalibrationParams ellipsoid;
  ellipsoid.model = ModelChoice::Ellipsoid;
  expect_error(rotation(kShimmerOffsetUt, RotationCoverage::FullSphere, 120, 1), ellipsoid, C::TooFewSamples);

  auto nan = rotation(kShimmerOffsetUt, RotationCoverage::FullSphere, 500, 1);
  nan[123].mag.z() = std::numeric_limits<double>::quiet_NaN();
  expect_error(nan, automatic, C::NonFinite);
  CalibrationParams skip;
  skip.skip_non_finite = true;
  const CalibrationResult r = calibrate(nan, skip);
  EXPECT_EQ(r.skipped_non_finite, 1u);
  EXPECT_EQ(r.samples, 499u);

  auto stuck = rotation(kShimmerOffsetUt, RotationCoverage::FullSphere, 500, 1);
  for (auto& s : stuck) s.mag.x() = 0.0;
  expect_error(stuck, automatic, C::StuckAxis);

  CalibrationParams circle;
  circle.model = ModelChoice::Circle;
  expect_error(rotation(kShimmerOffsetUt, RotationCoverage::FullSphere, 500, 1), circle, C::NotPlanar);
}

TEST(Calibrator, ModelKeys) {
  for (auto m : {ModelChoice::Auto, ModelChoice::Circle, ModelChoice::Sphere, ModelChoice::AxisEllipsoid,
                 ModelChoice::Ellipsoid})
    EXPECT_EQ(model_choice_from_key(model_choice_key(m)), m);
  EXPECT_FALSE(model_choice_from_key("hard"));
}
