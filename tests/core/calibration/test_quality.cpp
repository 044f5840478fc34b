// Quality metrics and acceptance: the equal-area regions, gaps for full and half coverage,
// variance and wobble against a wrong offset, the field range check, and the hysteresis.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "calibration/acceptance_gate.h"
#include "calibration/quality_metrics.h"
#include "calibration/sphere_fit.h"
#include "calibration/sphere_regions.h"
#include "calibration_test_util.h"

using namespace lodestone;
using lodestone::test::rotation_points;

TEST(SphereRegions, HundredRegionsOfEqualArea) {
  const SphereRegions r(100);
  EXPECT_EQ(r.count(), 100);
  int total = 0;
  for (int n : r.zone_sizes()) total += n;
  EXPECT_EQ(total, 100);
  EXPECT_EQ(r.zone_sizes().front(), 1);
  EXPECT_EQ(r.zone_sizes().back(), 1);
  // Uniform directions land evenly: each region's share within 4 sigma of 1 %.
  std::mt19937_64 rng(1);
  std::normal_distribution<double> g(0, 1);
  std::vector<int> counts(100, 0);
  const int n = 400000;
  for (int i = 0; i < n; ++i) ++counts[static_cast<std::size_t>(r.region_of(Vec3(g(rng), g(rng), g(rng))))];
  const double expect = n / 100.0, sigma = std::sqrt(expect);
  for (int c : counts) EXPECT_NEAR(c, expect, 4.5 * sigma);
  // Every region's centre belongs to it.
  for (int k = 0; k < 100; ++k) EXPECT_EQ(r.region_of(r.centre(k)), k);
  EXPECT_EQ(r.region_of(Vec3::Zero()), -1);
}

TEST(Quality, FullRotationPassesHalfRotationIsFlaggedByGaps) {
  const auto full = rotation_points(kShimmerOffsetUt, RotationCoverage::FullSphere, 1000, 1);
  const FitResult ff = fit_sphere(full);
  const QualityMetrics qf = sphere_quality(full, ff.calibration);
  EXPECT_LT(qf.gaps_pct, 2.0);
  EXPECT_LT(qf.variance_pct, 1.5);
  EXPECT_LT(qf.wobble_pct, 1.0);
  EXPECT_NEAR(qf.fit_error_pct, ff.fit_error_pct, 1e-9);
  EXPECT_TRUE(qf.field_in_range);

  const auto half = rotation_points(kShimmerOffsetUt, RotationCoverage::UpperHalf, 1000, 1);
  const FitResult fh = fit_sphere(half);
  const QualityMetrics qh = sphere_quality(half, fh.calibration);
  EXPECT_GT(qh.gaps_pct, 40.0);   // about half of the 100 regions empty
  EXPECT_LT(qh.gaps_pct, 60.0);
  AcceptanceGate gate;
  EXPECT_TRUE(gate.update(qf));
  AcceptanceGate gate2;
  EXPECT_FALSE(gate2.update(qh));
  ASSERT_FALSE(gate2.shortfalls(qh).empty());
  EXPECT_NE(gate2.shortfalls(qh).front().find("gaps"), std::string::npos);
}

TEST(Quality, WobbleAndVarianceGrowWithAWrongOffset) {
  const auto pts = rotation_points(kSmartphoneOffsetUt, RotationCoverage::FullSphere, 1000, 3);
  Calibration right = fit_sphere(pts).calibration;
  Calibration wrong = right;
  wrong.offset += Vec3(4.0, -2.0, 3.0);  // 5.4 uT off, about 11 % of the field
  const QualityMetrics qr = sphere_quality(pts, right);
  const QualityMetrics qw = sphere_quality(pts, wrong);
  // Regions are assigned by the corrected direction, so a centring error d shows radially: each
  // centroid moves by (d . e) e, whose mean over a full sphere is d / 3.
  const double d = Vec3(4.0, -2.0, 3.0).norm();
  EXPECT_NEAR(qw.wobble_pct, 100.0 * d / (3.0 * right.field_ut), 0.6);
  EXPECT_GT(qw.wobble_pct, 5.0 * qr.wobble_pct);
  EXPECT_GT(qw.variance_pct, 3.0 * qr.variance_pct);
  EXPECT_GT(qw.fit_error_pct, 3.0 * qr.fit_error_pct);
}

TEST(Quality, FieldRangeAndExpectedField) {
  const auto pts = rotation_points(kShimmerOffsetUt, RotationCoverage::FullSphere, 500, 2);
  Calibration c = fit_sphere(pts).calibration;
  QualityParams p;
  p.expected_field_ut = kDemoSiteFieldUt;
  const QualityMetrics ok = sphere_quality(pts, c, p);
  ASSERT_TRUE(ok.field_deviation_pct);
  EXPECT_NEAR(*ok.field_deviation_pct, 0.0, 0.5);
  EXPECT_TRUE(ok.field_ok());
  // A sensor with a 2x gain error reads ~97 uT: outside 22-67 uT, never accepted however good the coverage.
  std::vector<Vec3> doubled;
  for (const auto& v : pts) doubled.push_back(2.0 * v);
  const Calibration c2 = fit_sphere(doubled).calibration;
  const QualityMetrics bad = sphere_quality(doubled, c2, p);
  EXPECT_FALSE(bad.field_in_range);
  EXPECT_FALSE(bad.field_ok());
  AcceptanceGate gate;
  EXPECT_FALSE(gate.update(bad));
  EXPECT_TRUE(gate.update(ok));
  EXPECT_FALSE(gate.update(bad));  // withdrawn at once, no hysteresis for an impossible field
  // 30 % below the expected field while in range: refused through the tolerance.
  std::vector<Vec3> weak;
  for (const auto& v : pts) weak.push_back(0.7 * v);
  const QualityMetrics qweak = sphere_quality(weak, fit_sphere(weak).calibration, p);
  EXPECT_TRUE(qweak.field_in_range);
  EXPECT_FALSE(qweak.field_matches_expected);
}

TEST(AcceptanceGate, HysteresisAcceptsLowWithdrawsOnlyWhenAllAreHigh) {
  const auto metrics = [](double gaps, double var, double wob, double fit) {
    QualityMetrics q;
    q.gaps_pct = gaps;
    q.variance_pct = var;
    q.wobble_pct = wob;
    q.fit_error_pct = fit;
    q.field_ut = 48.7;
    return q;
  };
  AcceptanceGate g;
  EXPECT_FALSE(g.update(metrics(16, 1, 1, 1)));   // gaps not yet below 15
  EXPECT_FALSE(g.update(metrics(14, 4.6, 1, 1))); // variance not below 4.5
  EXPECT_TRUE(g.update(metrics(14, 4.4, 3.9, 4.9)));
  // Between the bands: stays accepted.
  EXPECT_TRUE(g.update(metrics(18, 4.8, 4.5, 5.5)));
  // Three of four above the withdraw limits: still accepted (the rule needs all four).
  EXPECT_TRUE(g.update(metrics(25, 6, 6, 5.9)));
  EXPECT_TRUE(g.update(metrics(25, 6, 4.9, 7)));
  // All four above: withdrawn.
  EXPECT_FALSE(g.update(metrics(21, 5.1, 5.1, 6.1)));
  // Between the bands again: stays withdrawn.
  EXPECT_FALSE(g.update(metrics(18, 4.8, 4.5, 5.5)));
  EXPECT_TRUE(g.update(metrics(10, 2, 2, 2)));
  g.reset();
  EXPECT_FALSE(g.accepted());
}
