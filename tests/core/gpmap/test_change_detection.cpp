// Change detection against a GP map: the demo cabinet that moved is found at both of its places
// and nowhere else, a re-survey without a change finds nothing, a recording's offset is not a
// change, regions are grouped and filtered as documented, and the live monitor's hysteresis.
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>

#include <gtest/gtest.h>

#include "gpmap/change_detection.h"
#include "gpmap/gp_site_map.h"
#include "sim/demo_site.h"

namespace lodestone {
namespace {

Point2 centre_of(const Polygon& r) {
  Point2 c{0, 0};
  for (const Point2& p : r) c = {c.x + p.x / static_cast<double>(r.size()), c.y + p.y / static_cast<double>(r.size())};
  return c;
}

struct Demo {
  SiteData house, moved, unchanged;
  SiteGpMap map;
};

const Demo& demo() {
  static const Demo d = [] {
    DemoOptions o;
    o.keep_raw_samples = false;
    o.walk_count = 0;
    Demo out{make_demo_house(o), make_demo_resurvey(o, true), make_demo_resurvey(o, false), {}};
    out.map = build_site_gp_map(out.house, Component::F);
    return out;
  }();
  return d;
}

// A fingerprint is a mean of 200 samples, so one flagged cell is evidence on its own: the 1 m grid
// sees a 5 A m^2 dipole 0.4 m down in the one cell over or beside it (min_readings 1, as
// `changes` uses for fingerprints).
ChangeOptions for_fingerprints() {
  ChangeOptions o;
  o.min_readings = 1;
  return o;
}

TEST(ChangeDetection, TheMovedCabinetIsFoundAtBothPlacesAndNowhereElse) {
  const Demo& d = demo();
  const DemoCabinetMove move = demo_cabinet_move();
  const Point2 was = centre_of(move.old_rect), is = centre_of(move.new_rect);
  const ChangeResult r = detect_changes(d.map.map, change_readings_from_fingerprints(d.moved.fingerprints, Component::F),
                                        for_fingerprints());
  EXPECT_EQ(r.n, static_cast<int>(d.moved.fingerprints.size()));
  EXPECT_EQ(r.z.size(), d.moved.fingerprints.size());
  int near_old = 0, near_new = 0;
  for (const ChangeRegion& g : r.regions) {
    std::printf("region (%.2f, %.2f) radius %.2f m, max |z| %.1f, mean change %+.2f uT, %d readings\n", g.centre.x,
                g.centre.y, g.radius_m, g.max_abs_z, g.mean_delta_ut, g.n);
    const double d_old = distance(g.centre, was), d_new = distance(g.centre, is);
    EXPECT_LT(std::min(d_old, d_new), 2.0) << "a region away from the cabinet at " << g.centre.x << ", " << g.centre.y;
    near_old += d_old < 2.0 ? 1 : 0;
    near_new += d_new < 2.0 ? 1 : 0;
    EXPECT_GT(g.max_abs_z, 3.0);
    EXPECT_GE(g.radius_m, 0.5 * r.link_m);
  }
  EXPECT_GE(near_old, 1);
  EXPECT_GE(near_new, 1);
  // Taking the cabinet away lowers F where it stood; it raises F beside its new place (south of a
  // dipole along the Earth's field).
  for (const ChangeRegion& g : r.regions) {
    if (distance(g.centre, was) < 2.0) {
      EXPECT_LT(g.mean_delta_ut, -3.0);
    } else {
      EXPECT_GT(g.mean_delta_ut, 3.0);
    }
  }
  // The regions come largest |z| first.
  for (size_t i = 1; i < r.regions.size(); ++i) EXPECT_GE(r.regions[i - 1].max_abs_z, r.regions[i].max_abs_z);
  // Two or three cells see a dipole this small, not the house.
  EXPECT_LT(r.flagged_pct, 2.0);
  EXPECT_LT(std::abs(r.offset_ut), 0.2);
}

TEST(ChangeDetection, AReSurveyWithoutAChangeFindsNothing) {
  const Demo& d = demo();
  const ChangeResult r = detect_changes(
      d.map.map, change_readings_from_fingerprints(d.unchanged.fingerprints, Component::F), for_fingerprints());
  EXPECT_TRUE(r.regions.empty());
  EXPECT_EQ(r.flagged_pct, 0.0);
  double worst = 0;
  for (double z : r.z) worst = std::max(worst, std::abs(z));
  EXPECT_GT(worst, 0.3);   // real residuals, not zeros
  EXPECT_LT(std::abs(r.offset_ut), 0.2);
}

// A map of a known smooth field from dense noise-free readings, so residuals are the changes planted.
struct Synthetic {
  GpFieldMap map;
  static double field(double x, double y) { return 48 + 3 * std::sin(0.7 * x) * std::cos(0.5 * y); }
};

const Synthetic& synthetic() {
  static const Synthetic s = [] {
    GpInput in;
    for (double x = 0; x <= 20; x += 0.25)
      for (double y = 0; y <= 10; y += 0.25) in.obs.push_back({x, y, Synthetic::field(x, y), 0.0, 0, 0.0});
    GpHyper h;
    h.mean_ut = 48;
    h.signal_sd_ut = 2.5;
    h.length_scale_m = 1.2;
    h.noise_sd_ut = 0.2;
    return Synthetic{GpFieldMap(in, h)};
  }();
  return s;
}

// A walk along y = 5 with 0.1 m between readings, noise 0.2 uT, a recording offset, and a change
// of +3 uT over 9 <= x <= 10.
std::vector<ChangeReading> walk_with_change(double offset, double change) {
  std::mt19937 rng(4);
  std::normal_distribution<double> e(0, 0.2);
  std::vector<ChangeReading> out;
  for (int i = 0; i <= 200; ++i) {
    const double x = 0.1 * i, y = 5.0;
    const double v = Synthetic::field(x, y) + offset + e(rng) + (x >= 9 && x <= 10 ? change : 0.0);
    out.push_back({x, y, v, 0.0, 0.1 * i});
  }
  return out;
}

TEST(ChangeDetection, ARecordingsOffsetIsRemovedNotReported) {
  const auto readings = walk_with_change(2.0, 0.0);
  const ChangeResult r = detect_changes(synthetic().map, readings);
  EXPECT_NEAR(r.offset_ut, 2.0, 0.1);
  EXPECT_LT(r.flagged_pct, 1.0);
  EXPECT_TRUE(r.regions.empty());
  ChangeOptions keep;
  keep.remove_offset = false;
  const ChangeResult k = detect_changes(synthetic().map, readings, keep);
  EXPECT_EQ(k.offset_ut, 0.0);
  // 2 uT against a reading sd of about 0.3 uT: every reading is off, and it is one long region.
  EXPECT_GT(k.flagged_pct, 95.0);
  ASSERT_EQ(k.regions.size(), 1u);
  EXPECT_NEAR(k.regions[0].mean_delta_ut, 2.0, 0.1);
  EXPECT_NEAR(k.regions[0].centre.x, 10.0, 0.3);
  EXPECT_NEAR(k.regions[0].radius_m, 10.0, 0.3);
}

TEST(ChangeDetection, FlaggedReadingsAreGroupedIntoRegions) {
  const auto readings = walk_with_change(0.0, 3.0);
  const ChangeResult r = detect_changes(synthetic().map, readings);
  EXPECT_EQ(r.n, 201);
  EXPECT_EQ(r.link_m, 1.2);   // the length-scale, above the 1 m floor
  ASSERT_EQ(r.regions.size(), 1u);
  const ChangeRegion& g = r.regions[0];
  EXPECT_NEAR(g.centre.x, 9.5, 0.15);
  EXPECT_NEAR(g.centre.y, 5.0, 1e-9);
  EXPECT_NEAR(g.n, 11, 1);
  EXPECT_NEAR(g.mean_delta_ut, 3.0, 0.3);
  EXPECT_NEAR(g.radius_m, 0.6, 1e-9);   // half the link: the members span only 1 m
  EXPECT_NEAR(r.flagged_pct, 100.0 * g.n / 201, 1e-9);

  // Two changes farther apart than the link are two regions; one flagged reading alone is none.
  auto two = walk_with_change(0.0, 3.0);
  for (auto& c : two)
    if (c.x >= 15.95 && c.x <= 16.55) c.value -= 5.0;
  two[40].value += 6.0;   // x = 4: a single spike
  const ChangeResult t = detect_changes(synthetic().map, two);
  ASSERT_EQ(t.regions.size(), 2u);
  EXPECT_NEAR(t.regions[0].centre.x, 16.25, 0.1);   // -5 uT: the larger |z| first
  EXPECT_LT(t.regions[0].mean_delta_ut, -4.0);
  EXPECT_NEAR(t.regions[1].centre.x, 9.5, 0.15);
  ChangeOptions singles;
  singles.min_readings = 1;
  EXPECT_EQ(detect_changes(synthetic().map, two, singles).regions.size(), 3u);
  ChangeOptions high;
  high.threshold_z = 100;
  const ChangeResult none = detect_changes(synthetic().map, two, high);
  EXPECT_EQ(none.flagged_pct, 0.0);
  EXPECT_TRUE(none.regions.empty());
}

TEST(ChangeDetection, BadInputIsRefusedNeverNaN) {
  auto readings = walk_with_change(0.0, 0.0);
  EXPECT_THROW(detect_changes(synthetic().map, {readings[0], readings[1]}), GpError);
  EXPECT_THROW(detect_changes(synthetic().map, {}), GpError);
  readings[7].x = std::nan("");
  try {
    detect_changes(synthetic().map, readings);
    FAIL() << "a NaN position was accepted";
  } catch (const GpError& e) {
    EXPECT_NE(std::string(e.what()).find("non-finite"), std::string::npos) << e.what();
  }
  readings[7].x = 0.7;
  readings[9].value = std::numeric_limits<double>::infinity();
  EXPECT_THROW(detect_changes(synthetic().map, readings), GpError);
  readings[9].value = 48;
  ChangeOptions bad;
  bad.threshold_z = 0;
  EXPECT_THROW(detect_changes(synthetic().map, readings, bad), std::invalid_argument);
  bad = {};
  bad.min_readings = 0;
  EXPECT_THROW(detect_changes(synthetic().map, readings, bad), std::invalid_argument);
  // Far outside the map's data nothing is compared (the map is its prior there): no NaN share,
  // no region, and the readings are counted as unmapped.
  std::vector<ChangeReading> far = {{500, 500, 48}, {501, 500, 49}, {500, 501, 60}};
  const ChangeResult r = detect_changes(synthetic().map, far);
  EXPECT_EQ(r.n, 0);
  EXPECT_EQ(r.unmapped, 3);
  EXPECT_EQ(r.flagged_pct, 0.0);
  EXPECT_TRUE(r.regions.empty());
  EXPECT_EQ(r.offset_ut, 0.0);
  // Half inside, half outside: only the inside ones are compared.
  std::vector<ChangeReading> mixed(readings.begin(), readings.begin() + 20);
  mixed.insert(mixed.end(), far.begin(), far.end());
  const ChangeResult m = detect_changes(synthetic().map, mixed);
  EXPECT_EQ(m.n, 20);
  EXPECT_EQ(m.unmapped, 3);
  for (size_t i = 0; i < 20; ++i) EXPECT_TRUE(std::isfinite(m.z[i]));
}

TEST(ChangeDetection, FingerprintAndWalkReadings) {
  const Demo& d = demo();
  const auto fps = change_readings_from_fingerprints(d.house.fingerprints, Component::F);
  ASSERT_EQ(fps.size(), d.house.fingerprints.size());
  const Fingerprint& f0 = d.house.fingerprints[0];
  EXPECT_EQ(fps[0].value, value(f0.mean, Component::F));
  const double sd = value(f0.stddev, Component::F);
  EXPECT_NEAR(fps[0].known_var, sd * sd / f0.sample_count, 1e-12);
  EXPECT_TRUE(fps[0].is_mean);
  DemoOptions o;
  o.samples_per_cell = 2;
  const SiteData h = make_demo_house(o);
  const Walk& w = h.walks[0];
  const auto all = change_readings_from_walk(w, Component::F, 0.0);
  const auto thin = change_readings_from_walk(w, Component::F, 1.0);
  EXPECT_EQ(all.size(), w.samples.size());   // the demo walk has ground truth throughout
  EXPECT_NEAR(static_cast<double>(thin.size()), w.duration() + 1, 1.5);
  EXPECT_FALSE(all[0].is_mean);
  EXPECT_EQ(all[0].known_var, 0.0);
}

TEST(LiveBandMonitor, OffBandAfterKOutsideAndBackAfterKInside) {
  LiveBandMonitor m(3.0, 3);
  EXPECT_FALSE(m.add(0.5));
  EXPECT_FALSE(m.add(4.0));
  EXPECT_FALSE(m.add(-5.0));
  EXPECT_FALSE(m.add(1.0));    // the run of outside readings is broken
  EXPECT_FALSE(m.add(4.0));
  EXPECT_FALSE(m.add(4.0));
  EXPECT_TRUE(m.add(-3.5));    // third in a row, either sign
  EXPECT_TRUE(m.add(0.0));
  EXPECT_TRUE(m.add(std::nan("")));   // no prediction: no evidence either way
  EXPECT_TRUE(m.add(0.0));
  EXPECT_TRUE(m.add(7.0));     // back outside: the inside run restarts
  EXPECT_TRUE(m.add(0.0));
  EXPECT_TRUE(m.add(0.0));
  EXPECT_FALSE(m.add(3.0));    // |z| = 3 is inside (flagged is beyond the threshold)
  EXPECT_FALSE(m.off_band());
  m.add(9);
  m.add(9);
  m.add(9);
  EXPECT_TRUE(m.off_band());
  m.reset();
  EXPECT_FALSE(m.off_band());
  EXPECT_TRUE(LiveBandMonitor(2.0, 1).add(2.5));
  EXPECT_THROW(LiveBandMonitor(3.0, 0), std::invalid_argument);
  EXPECT_THROW(LiveBandMonitor(-1.0, 3), std::invalid_argument);
}

}  // namespace
}  // namespace lodestone
