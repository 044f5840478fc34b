// The static test against known answers, and Table V's comparison against the paper's numbers.
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "diagnostics/static_comparison.h"
#include "diagnostics/static_test.h"

namespace lodestone::diagnostics {
namespace {

RawSample at(double t, double x, double y, double z) {
  RawSample s;
  s.t = t;
  s.mag = Vec3(x, y, z);
  return s;
}

TEST(StaticTest, MeanAndSampleStandardDeviationPerComponent) {
  StaticTest test(5);
  // X' = 1..5: mean 3, sample sd sqrt(2.5). Y' constant, Z' = -2 x X'.
  for (int i = 1; i <= 5; ++i) EXPECT_TRUE(test.add(at(0.1 * i, i, 10.0, -2.0 * i)));
  EXPECT_TRUE(test.complete());
  EXPECT_FALSE(test.add(at(1.0, 100, 100, 100)));  // beyond N: ignored
  const StaticTestResult r = test.result();
  EXPECT_EQ(r.samples, 5u);
  EXPECT_NEAR(r[Component::Xs].mean_ut, 3.0, 1e-12);
  EXPECT_NEAR(r[Component::Xs].sd_ut, std::sqrt(2.5), 1e-12);
  EXPECT_NEAR(r[Component::Ys].mean_ut, 10.0, 1e-12);
  EXPECT_NEAR(r[Component::Ys].sd_ut, 0.0, 1e-12);
  EXPECT_NEAR(r[Component::Zs].mean_ut, -6.0, 1e-12);
  EXPECT_NEAR(r[Component::Zs].sd_ut, 2.0 * std::sqrt(2.5), 1e-12);
  EXPECT_DOUBLE_EQ(r[Component::Xs].min_ut, 1.0);
  EXPECT_DOUBLE_EQ(r[Component::Xs].max_ut, 5.0);
  double f_sum = 0.0;
  for (int i = 1; i <= 5; ++i) f_sum += std::sqrt(i * i + 100.0 + 4.0 * i * i);
  EXPECT_NEAR(r[Component::F].mean_ut, f_sum / 5.0, 1e-12);
  EXPECT_NEAR(r[Component::Hs].mean_ut, [] {
    double s = 0;
    for (int i = 1; i <= 5; ++i) s += std::hypot(i, 10.0);
    return s / 5.0;
  }(), 1e-12);
  EXPECT_FALSE(r[Component::V].valid());  // no gravity, no tilt-compensated Z
  EXPECT_NEAR(r.duration_s(), 0.4, 1e-12);
  EXPECT_NEAR(r.rate_hz(), 10.0, 1e-9);
}

TEST(StaticTest, NoisySensorGivesItsNoiseAndTiltComponents) {
  // A level sensor with 0.5 uT Gaussian noise (the paper's Table III spread).
  std::mt19937_64 rng(3);
  std::normal_distribution<double> noise(0.0, 0.5);
  StaticTest test(20000);
  for (int i = 0; i < 20000; ++i) {
    RawSample s = at(i / 200.0, 15.0 + noise(rng), 2.4 + noise(rng), -33.0 + noise(rng));
    s.accel = Vec3(0, 0, 9.81);  // up along +z': level
    test.add(s);
  }
  const StaticTestResult r = test.result();
  for (Component c : {Component::Xs, Component::Ys, Component::Zs}) EXPECT_NEAR(r[c].sd_ut, 0.5, 0.01);
  EXPECT_NEAR(r[Component::Xs].mean_ut, 15.0, 0.02);
  EXPECT_NEAR(r[Component::F].mean_ut, std::sqrt(15.0 * 15.0 + 2.4 * 2.4 + 33.0 * 33.0), 0.02);
  EXPECT_NEAR(r[Component::F].sd_ut, 0.5, 0.02);  // noise along the field direction
  ASSERT_TRUE(r[Component::V].valid());
  EXPECT_NEAR(r[Component::V].mean_ut, 33.0, 0.02);  // positive down, the device level
  EXPECT_EQ(r[Component::V].n, 20000u);
  EXPECT_NEAR(r.rate_hz(), 200.0, 1e-6);
}

TEST(StaticTest, SkipsNonFiniteReadingsAndResets) {
  StaticTest test(3);
  EXPECT_FALSE(test.add(at(0, NAN, 1, 1)));
  EXPECT_TRUE(test.add(at(0, 1, 1, 1)));
  EXPECT_EQ(test.result().rejected, 1u);
  EXPECT_NEAR(test.progress(), 1.0 / 3.0, 1e-12);
  EXPECT_TRUE(std::isnan(test.result()[Component::Xs].sd_ut));  // one sample has no spread
  test.reset();
  EXPECT_EQ(test.count(), 0u);
  EXPECT_EQ(test.result().rejected, 0u);
  StaticTest open(0);  // no target: runs until stopped
  for (int i = 0; i < 1000; ++i) open.add(at(i, 1, 2, 3));
  EXPECT_FALSE(open.complete());
  EXPECT_EQ(open.count(), 1000u);
}

StaticTestResult from_table(double mx, double sx, double my, double sy, double mz, double sz, double mf, double sf) {
  StaticTestResult r;
  r.samples = 200;  // "the results of the 200 samples are presented in Table V"
  auto set = [&](Component c, double m, double s) {
    auto& k = r.components[static_cast<int>(c)];
    k.n = 200;
    k.mean_ut = m;
    k.sd_ut = s;
  };
  set(Component::Xs, mx, sx);
  set(Component::Ys, my, sy);
  set(Component::Zs, mz, sz);
  set(Component::F, mf, sf);
  return r;
}

TEST(StaticComparison, ReproducesTableVDifferences) {
  // Table V: smartphone without and with hand contact; "differences in %".
  const StaticTestResult no_hand = from_table(14.33, 0.55, 1.21, 0.50, -33.80, 0.52, 36.74, 0.54);
  const StaticTestResult hand = from_table(14.48, 0.48, 0.93, 0.55, -33.32, 0.52, 36.35, 0.51);
  const StaticComparison c = compare_static_tests(no_hand, hand);
  ASSERT_EQ(c.rows.size(), 4u);  // only the components both runs have
  struct Expect { Component c; double dmu, dsigma; };
  for (const Expect& e : {Expect{Component::Xs, 98.96, 114.58}, Expect{Component::Ys, 130.11, 90.91},
                          Expect{Component::Zs, 101.44, 100.00}, Expect{Component::F, 101.07, 105.88}}) {
    const ComponentComparison* row = c.find(e.c);
    ASSERT_NE(row, nullptr);
    EXPECT_NEAR(row->mean_ratio_pct, e.dmu, 0.005) << component_name(e.c);
    EXPECT_NEAR(row->sd_ratio_pct, e.dsigma, 0.005) << component_name(e.c);
  }
  const ComponentComparison* x = c.find(Component::Xs);
  EXPECT_NEAR(x->mean_diff_ut, 0.15, 1e-9);
  EXPECT_NEAR(x->z, 0.15 / std::sqrt((0.55 * 0.55 + 0.48 * 0.48) / 200.0), 1e-9);
  EXPECT_EQ(c.find(Component::Hs), nullptr);
}

TEST(StaticComparison, ZeroDenominatorIsNotANumber) {
  const StaticTestResult a = from_table(1, 0.5, 1, 0.5, 1, 0.5, 1.7, 0.5);
  const StaticTestResult b = from_table(0, 0, 1, 0.5, 1, 0.5, 1.7, 0.5);
  const auto comparison = compare_static_tests(a, b);  // find() points into it: keep it alive
  const ComponentComparison* x = comparison.find(Component::Xs);
  ASSERT_NE(x, nullptr);
  EXPECT_TRUE(std::isnan(x->mean_ratio_pct));
  EXPECT_TRUE(std::isnan(x->sd_ratio_pct));
}

}  // namespace
}  // namespace lodestone::diagnostics
