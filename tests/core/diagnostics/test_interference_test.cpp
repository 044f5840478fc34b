// The interference test: a baseline, then events with threshold and hysteresis, with known answers.
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "diagnostics/interference_test.h"
#include "io/json_reader.h"

namespace lodestone::diagnostics {
namespace {

const Vec3 kEarth(15.0, 2.4, -33.0);

RawSample at(double t, const Vec3& m) {
  RawSample s;
  s.t = t;
  s.mag = m;
  return s;
}

TEST(InterferenceTest, ValidatesItsParameters) {
  InterferenceParams p;
  EXPECT_EQ(validate(p), "");
  p.hysteresis_ut = p.threshold_ut;
  EXPECT_NE(validate(p), "");
  EXPECT_THROW(InterferenceTest{p}, std::invalid_argument);
  p = {};
  p.baseline_samples = 1;
  EXPECT_NE(validate(p), "");
  p = {};
  p.threshold_ut = -1;
  EXPECT_NE(validate(p), "");
}

TEST(InterferenceTest, FindsWhenAnApproachingObjectDisturbsTheField) {
  // 200 Hz, 0.5 uT noise; the baseline takes 100 samples (0.5 s). From t = 5 s an object adds a
  // growing X' offset of 0.5 uT per second, so it reaches the 2 uT threshold at t = 9 s.
  std::mt19937_64 rng(11);
  std::normal_distribution<double> noise(0.0, 0.5);
  InterferenceParams p;
  p.smoothing_samples = 20;  // 0.1 s: noise of the mean ~0.11 uT per axis
  InterferenceTest test(p);
  int changes = 0;
  for (int i = 0; i < 200 * 12; ++i) {
    const double t = i / 200.0;
    const Vec3 object(t > 5.0 ? 0.5 * (t - 5.0) : 0.0, 0.0, 0.0);
    const Vec3 n(noise(rng), noise(rng), noise(rng));
    if (test.add(at(t, kEarth + object + n))) ++changes;
    if (i == 50) {
      EXPECT_EQ(test.phase(), InterferencePhase::Baseline);
      EXPECT_NEAR(test.baselineProgress(), 51.0 / 100.0, 1e-12);
    }
  }
  const InterferenceReport& r = test.report();
  EXPECT_EQ(changes, 2);  // baseline -> clear -> interfered
  EXPECT_EQ(r.phase, InterferencePhase::Interfered);
  EXPECT_NEAR(r.baseline_mag_ut.x(), kEarth.x(), 0.2);
  EXPECT_NEAR(r.baseline[Component::Xs].sd_ut, 0.5, 0.1);
  EXPECT_DOUBLE_EQ(r.monitor_start_t, 100 / 200.0);
  ASSERT_EQ(r.events.size(), 1u);
  const InterferenceEvent& e = r.events.front();
  EXPECT_TRUE(e.open);
  // The moving average lags half its window (0.05 s); the noise moves the crossing by ~0.2 s.
  EXPECT_NEAR(e.start_t, 9.05, 0.4);
  EXPECT_NEAR(r.first_interference_s(), e.start_t - 0.5, 1e-12);
  EXPECT_NEAR(e.peak_deviation_ut, 3.5, 0.3);  // 0.5 uT/s x 7 s at the end
  EXPECT_GT(e.peak_delta_ut.x(), 3.0);
  EXPECT_NEAR(e.peak_delta_ut.y(), 0.0, 0.4);
  EXPECT_GT(e.peak_delta_f_ut, 1.0);  // X' grows with the field's X' positive, so F grows too
  EXPECT_NEAR(r.max_deviation_ut, e.peak_deviation_ut, 1e-12);
}

TEST(InterferenceTest, HysteresisKeepsOneEventThroughAFlickeringReading) {
  InterferenceParams p;
  p.baseline_samples = 10;
  p.smoothing_samples = 1;
  p.confirm_samples = 1;
  p.threshold_ut = 2.0;
  p.hysteresis_ut = 0.5;
  InterferenceTest test(p);
  double t = 0.0;
  for (int i = 0; i < 10; ++i) test.add(at(t += 0.1, kEarth));
  EXPECT_EQ(test.phase(), InterferencePhase::Clear);
  // Deviation alternates 2.1 / 1.8: above the threshold, never below 1.5: one event, still open.
  for (int i = 0; i < 20; ++i) test.add(at(t += 0.1, kEarth + Vec3(0, i % 2 ? 1.8 : 2.1, 0)));
  EXPECT_EQ(test.report().events.size(), 1u);
  EXPECT_EQ(test.phase(), InterferencePhase::Interfered);
  test.add(at(t += 0.1, kEarth + Vec3(0, 1.4, 0)));  // below 1.5: over
  EXPECT_EQ(test.phase(), InterferencePhase::Clear);
  const InterferenceEvent& e = test.report().events.front();
  EXPECT_FALSE(e.open);
  EXPECT_NEAR(e.start_t, 1.1, 1e-9);
  EXPECT_NEAR(e.end_t, t, 1e-9);
  EXPECT_NEAR(e.peak_deviation_ut, 2.1, 1e-9);
  // Without hysteresis the same reading would have made ten events.
  p.hysteresis_ut = 0.0;
  InterferenceTest plain(p);
  t = 0.0;
  for (int i = 0; i < 10; ++i) plain.add(at(t += 0.1, kEarth));
  for (int i = 0; i < 20; ++i) plain.add(at(t += 0.1, kEarth + Vec3(0, i % 2 ? 1.8 : 2.1, 0)));
  EXPECT_EQ(plain.report().events.size(), 10u);
}

TEST(InterferenceTest, TotalIntensityIgnoresARotationOfTheField) {
  InterferenceParams p;
  p.baseline_samples = 10;
  p.smoothing_samples = 1;
  p.confirm_samples = 2;
  p.measure = InterferenceMeasure::Total;
  InterferenceTest total(p);
  p.measure = InterferenceMeasure::Vector;
  InterferenceTest vector(p);
  const Vec3 rotated(kEarth.y(), -kEarth.x(), kEarth.z());  // same |B|, turned 90 deg about z'
  double t = 0;
  for (int i = 0; i < 30; ++i) {
    const Vec3 m = i < 10 ? kEarth : rotated;
    total.add(at(t, m));
    vector.add(at(t, m));
    t += 0.1;
  }
  EXPECT_TRUE(total.report().events.empty());
  EXPECT_NEAR(total.report().deviation_ut, 0.0, 1e-9);
  ASSERT_EQ(vector.report().events.size(), 1u);
  EXPECT_NEAR(vector.report().events[0].peak_deviation_ut, (rotated - kEarth).norm(), 1e-9);
  EXPECT_NEAR(vector.report().events[0].start_t, 1.0, 1e-9);  // first of the two confirming readings
}

TEST(InterferenceTest, ThePeakCountsTheConfirmingReadings) {
  InterferenceParams p;
  p.baseline_samples = 5;
  p.smoothing_samples = 1;
  p.confirm_samples = 3;
  InterferenceTest test(p);
  double t = 0;
  for (int i = 0; i < 5; ++i) test.add(at(t += 1, kEarth));
  for (double d : {9.0, 4.0, 3.0, 2.5}) test.add(at(t += 1, kEarth + Vec3(d, 0, 0)));  // a spike, then fading
  ASSERT_EQ(test.report().events.size(), 1u);
  const InterferenceEvent& e = test.report().events.front();
  EXPECT_DOUBLE_EQ(e.start_t, 6.0);
  EXPECT_DOUBLE_EQ(e.peak_deviation_ut, 9.0);
  EXPECT_DOUBLE_EQ(e.peak_t, 6.0);
  EXPECT_DOUBLE_EQ(e.peak_delta_ut.x(), 9.0);
}

TEST(InterferenceTest, ResetTakesANewBaselineAndNonFiniteIsSkipped) {
  InterferenceParams p;
  p.baseline_samples = 5;
  p.smoothing_samples = 1;
  p.confirm_samples = 1;
  InterferenceTest test(p);
  for (int i = 0; i < 5; ++i) test.add(at(i, kEarth));
  test.add(at(5, kEarth + Vec3(10, 0, 0)));
  EXPECT_EQ(test.report().events.size(), 1u);
  EXPECT_FALSE(test.add(at(6, Vec3(NAN, 0, 0))));
  EXPECT_EQ(test.report().rejected, 1u);
  test.reset();
  EXPECT_EQ(test.phase(), InterferencePhase::Baseline);
  EXPECT_TRUE(test.report().events.empty());
  for (int i = 0; i < 5; ++i) test.add(at(i, kEarth + Vec3(10, 0, 0)));  // the new normal
  test.add(at(5, kEarth + Vec3(10, 0, 0)));
  EXPECT_TRUE(test.report().events.empty());
}

TEST(InterferenceTest, RangeAsTableVI) {
  // An object at 1.48 cm/s first disturbs at 29 s and touches the sensor at 37.1 s: 12 cm.
  EXPECT_NEAR(interference_range_cm(1.48, 29.0, 37.108108), 12.0, 1e-4);
  EXPECT_TRUE(std::isnan(interference_range_cm(0.0, 29.0, 37.0)));
  EXPECT_TRUE(std::isnan(interference_range_cm(1.0, 29.0, 20.0)));
}

TEST(InterferenceTest, ReportAsJson) {
  InterferenceParams p;
  p.baseline_samples = 5;
  p.smoothing_samples = 1;
  p.confirm_samples = 1;
  InterferenceTest test(p);
  for (int i = 0; i < 5; ++i) test.add(at(i, kEarth));
  test.add(at(7, kEarth + Vec3(0, 0, -4)));
  const JsonValue doc = parse_json(interference_report_to_json(test.report(), 0), "mem");
  EXPECT_EQ(*doc.find("phase")->string(), "interfered");
  ASSERT_EQ(doc.find("events")->array()->size(), 1u);
  const JsonValue& e = (*doc.find("events")->array())[0];
  EXPECT_DOUBLE_EQ(*e.find("start_s")->number(), 0.0);  // the first monitored reading
  EXPECT_DOUBLE_EQ(*e.find("peak_deviation_ut")->number(), 4.0);
  EXPECT_DOUBLE_EQ(*doc.find("first_interference_s")->number(), 0.0);
  EXPECT_DOUBLE_EQ(*doc.find("params")->find("threshold_ut")->number(), 2.0);
}

}  // namespace
}  // namespace lodestone::diagnostics
