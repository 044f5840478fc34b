// A site's GP map: which readings it is built from, the cache hash of those readings, building
// from cached hyper-parameters, and the walkable grid the plans and exports evaluate it on.
#include <cmath>
#include <set>
#include <utility>

#include <gtest/gtest.h>

#include "gpmap/gp_site_map.h"
#include "sim/demo_site.h"

namespace lodestone {
namespace {

Fingerprint fingerprint_at(double x, double y, double f) {
  Fingerprint fp;
  fp.position = {x, y};
  fp.mean.fill(std::nan(""));
  fp.stddev.fill(std::nan(""));
  fp.mean[static_cast<int>(Component::F)] = f;
  fp.stddev[static_cast<int>(Component::F)] = 0.5;
  fp.sample_count = 50;
  return fp;
}

const SiteData& house() {
  static const SiteData sd = [] {
    DemoOptions o;
    o.samples_per_cell = 20;
    o.keep_raw_samples = false;
    return make_demo_house(o);
  }();
  return sd;
}

TEST(GpSiteMap, FingerprintsWhenThereAreThreeElseTheWalks) {
  const SiteData& h = house();
  const GpInput fps = gp_input_for_site(h, Component::F);
  EXPECT_EQ(fps.obs.size(), h.fingerprints.size());
  EXPECT_GT(fps.reading_sd_ut, 0.3);   // the within-capture sd of 0.5 uT sensor noise

  SiteData few = h;
  few.fingerprints.resize(2);
  const GpInput walks = gp_input_for_site(few, Component::F);
  EXPECT_EQ(walks.groups, static_cast<int>(h.walks.size()));
  // The demo walks run at 10 Hz: one reading per 0.1 s keeps nearly all of them.
  size_t samples = 0;
  for (const auto& w : h.walks) samples += w.samples.size();
  EXPECT_GT(walks.obs.size(), samples * 9 / 10);
  EXPECT_LE(walks.obs.size(), samples);
}

TEST(GpSiteMap, TheHashFollowsEveryInputAndNothingElse) {
  const GpInput in = gp_input_for_site(house(), Component::F);
  const std::uint64_t h = gp_input_hash(in);
  EXPECT_EQ(h, gp_input_hash(gp_input_for_site(house(), Component::F)));
  GpInput changed = in;
  changed.obs[100].value += 1e-9;
  EXPECT_NE(gp_input_hash(changed), h);
  changed = in;
  changed.obs[7].x = std::nextafter(changed.obs[7].x, 100.0);
  EXPECT_NE(gp_input_hash(changed), h);
  changed = in;
  changed.obs.pop_back();
  EXPECT_NE(gp_input_hash(changed), h);
  changed = in;
  changed.component = Component::H;
  EXPECT_NE(gp_input_hash(changed), h);
  changed = in;
  changed.dropped_no_value = 5;   // not an input of the fit
  EXPECT_EQ(gp_input_hash(changed), h);
  // -0 and +0 are the same position.
  GpInput a, b;
  a.obs = {{0.0, 1, 48}, {1, 0, 49}, {1, 1, 50}};
  b = a;
  b.obs[0].x = -0.0;
  EXPECT_EQ(gp_input_hash(a), gp_input_hash(b));
}

// The hash is stored in project files: the same readings must give the same number on every build
// and machine. The value was computed independently (FNV-1a 64 over little-endian words: version 1,
// component 3, reading sd 0.5, groups 1, count 1, then x 1, y 2, value 48, extra var 0, group 0,
// t 0).
TEST(GpSiteMap, TheHashIsStableAcrossBuilds) {
  GpInput in;
  in.component = Component::F;
  in.reading_sd_ut = 0.5;
  in.obs = {{1.0, 2.0, 48.0, 0.0, 0, 0.0}};
  EXPECT_EQ(gp_input_hash(in), 0xbf09d567bf7049afULL);
}

TEST(GpSiteMap, KnownHyperParametersSkipTheFit) {
  const SiteGpMap fitted = build_site_gp_map(house(), Component::F);
  EXPECT_GT(fitted.fit.cv_points, 0);
  const SiteGpMap cached = build_site_gp_map(house(), Component::F, &fitted.fit.hyper);
  EXPECT_EQ(cached.fit.cv_points, 0);
  EXPECT_EQ(cached.map.hyper().length_scale_m, fitted.fit.hyper.length_scale_m);
  for (const Point2 p : {Point2{2.5, 3.5}, Point2{9.1, 12.7}, Point2{13.5, 0.5}}) {
    EXPECT_DOUBLE_EQ(cached.map.predict(p.x, p.y).mean_ut, fitted.map.predict(p.x, p.y).mean_ut);
    EXPECT_DOUBLE_EQ(cached.map.predict(p.x, p.y).sd_ut, fitted.map.predict(p.x, p.y).sd_ut);
  }
  // Other hyper-parameters make another map.
  GpHyper other = fitted.fit.hyper;
  other.length_scale_m *= 3;
  const SiteGpMap smooth = build_site_gp_map(house(), Component::F, &other);
  EXPECT_GT(std::abs(smooth.map.predict(6.5, 3.5).mean_ut - fitted.map.predict(6.5, 3.5).mean_ut), 1e-3);
}

TEST(GpSiteMap, TooFewReadingsOrNaNPositionsAreRefused) {
  SiteData sd;
  sd.fingerprints = {fingerprint_at(0.5, 0.5, 48), fingerprint_at(1.5, 0.5, 49)};
  EXPECT_THROW(build_site_gp_map(sd, Component::F), GpError);
  sd.fingerprints.push_back(fingerprint_at(std::nan(""), 2.5, 47));
  try {
    build_site_gp_map(sd, Component::F);
    FAIL() << "a NaN position was accepted";
  } catch (const GpError& e) {
    EXPECT_NE(std::string(e.what()).find("non-finite"), std::string::npos) << e.what();
  }
  // H needs gravity: fingerprints without it have no H, and no map of H.
  sd.fingerprints.back().position.x = 2.5;
  EXPECT_NO_THROW(build_site_gp_map(sd, Component::F));
  EXPECT_THROW(build_site_gp_map(sd, Component::H), GpError);
}

TEST(GpSiteMap, WalkablePointsAreTheRoomsMinusTheObstacles) {
  const Site& site = house().site;
  const std::vector<Point2> at1 = walkable_points(site, house().fingerprints, 1.0);
  // The demo surveyed every walkable 1 m cell once: the same cells.
  ASSERT_EQ(at1.size(), house().fingerprints.size());
  std::set<std::pair<double, double>> fp_cells;
  for (const auto& fp : house().fingerprints) fp_cells.insert({fp.position.x, fp.position.y});
  for (const Point2& p : at1) EXPECT_TRUE(fp_cells.count({p.x, p.y})) << p.x << ", " << p.y;
  const std::vector<Point2> at05 = walkable_points(site, {}, 0.5);
  for (const Point2& p : at05) {
    EXPECT_GE(site.room_at(p), 0);
    EXPECT_FALSE(site.in_obstacle(p));
  }
  // 14 x 16 m less 3 + 2 + 2 m^2 of obstacles, four points per m^2.
  EXPECT_EQ(at05.size(), 4u * (14 * 16 - 7));
  EXPECT_THROW(walkable_points(site, {}, 0.0), std::invalid_argument);
}

TEST(GpSiteMap, WithoutRoomsTheSurveyedAreaAsTheHeatmapsMaskIt) {
  Site site;   // no rooms: within the IDW radius (2 m) of a fingerprint
  site.grid_origin = {0.25, 0.0};
  std::vector<Fingerprint> fps;
  for (int i = 0; i < 10; ++i) fps.push_back(fingerprint_at(0.5 + i, 5.0, 48 + i));
  const std::vector<Point2> pts = walkable_points(site, fps, 0.5);
  ASSERT_FALSE(pts.empty());
  double min_y = 1e9, max_y = -1e9;
  for (const Point2& p : pts) {
    double nearest = 1e9;
    for (const auto& fp : fps) nearest = std::min(nearest, distance(p, fp.position));
    EXPECT_LE(nearest, 2.0);
    // Aligned to the grid origin: cell centres at 0.25 + (i + 0.5) * 0.5.
    EXPECT_NEAR(std::remainder(p.x - 0.5, 0.5), 0.0, 1e-9);
    min_y = std::min(min_y, p.y);
    max_y = std::max(max_y, p.y);
  }
  EXPECT_NEAR(min_y, 3.25, 1e-9);
  EXPECT_NEAR(max_y, 6.75, 1e-9);
  // A site surveyed only by walks takes its area from the walks' positions.
  SiteData walked;
  walked.walks = house().walks;
  const std::vector<Point2> along = site_walkable_points(walked, 1.0);
  EXPECT_GT(along.size(), 20u);
  EXPECT_LT(along.size(), 14u * 16u + 100u);
}

}  // namespace
}  // namespace lodestone
