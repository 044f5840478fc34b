// The particle filter on a synthetic floor whose field is known in closed form: a surveyed
// database (a lawnmower walk), a tracked loop with drifting odometry. It must stay on the loop
// where dead reckoning drifts off, find the loop from an unknown start, keep every particle in the
// walkable area, survive NaN readings, say it is lost when the readings come from another building,
// and repeat itself exactly for a seed. The real walks are tests/cli/test_cli_track.cpp.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "motion/odometry.h"
#include "tracking/particle_filter.h"
#include "tracking/track_run.h"
#include "tracking/tracking_map.h"

namespace lodestone {
namespace {

// A field with structure on a ~1 m scale, like a building's, about the Earth's 48 uT.
double field(double x, double y) {
  return 48.0 + 4.0 * std::sin(1.3 * x + 0.4) * std::cos(0.9 * y) + 2.5 * std::cos(0.7 * x - 1.1 * y) +
         1.5 * std::sin(2.1 * y + 0.3 * x);
}

// A reading whose magnitude F is the field at p (the direction does not matter for F).
RawSample reading(double t, const Point2& p, SeededGaussian& noise, double offset = 0.0) {
  RawSample s;
  s.t = t;
  const double f = field(p.x, p.y) + offset + 0.2 * noise.next();
  s.mag = Vec3(0.0, 0.6 * f, -0.8 * f);
  return s;
}

// Walk along the polyline at `speed`, 10 readings a second, truth as poses.
Walk walk_along(const std::vector<Point2>& corners, double speed, std::uint64_t seed, double offset = 0.0) {
  Walk w;
  w.name = "synthetic";
  SeededGaussian noise(seed);
  double t = 0.0;
  for (std::size_t k = 0; k + 1 < corners.size(); ++k) {
    const Point2 a = corners[k], b = corners[k + 1];
    const double len = distance(a, b);
    const int n = std::max(1, static_cast<int>(len / (speed * 0.1)));
    for (int i = 0; i < n; ++i) {
      const double f = static_cast<double>(i) / n;
      const Point2 p{a.x + f * (b.x - a.x), a.y + f * (b.y - a.y)};
      w.samples.push_back(reading(t, p, noise, offset));
      w.poses.push_back(p);
      t += 0.1;
    }
  }
  return w;
}

// The survey: a lawnmower over the 10 x 8 m room every 0.5 m.
Walk survey() {
  std::vector<Point2> path;
  for (int row = 0; row <= 16; ++row) {
    const double y = 0.25 + 0.47 * row;
    if (row % 2 == 0) {
      path.push_back({0.25, y});
      path.push_back({9.75, y});
    } else {
      path.push_back({9.75, y});
      path.push_back({0.25, y});
    }
  }
  return walk_along(path, 1.0, 7);
}

// The tracked walk: three rounds of a loop through the room.
Walk loop(double offset = 0.0) {
  std::vector<Point2> path{{1, 1}};
  for (int r = 0; r < 3; ++r) {
    path.push_back({9, 1});
    path.push_back({9, 7});
    path.push_back({5, 4});
    path.push_back({1, 7});
    path.push_back({1, 1});
  }
  return walk_along(path, 1.0, 11, offset);
}

Site room() {
  Site s;
  s.name = "Room";
  s.rooms = {Room{"Room", {{0, 0}, {10, 0}, {10, 8}, {0, 8}}}};
  s.obstacles = {{{4.5, 5.5}, {5.5, 5.5}, {5.5, 6.5}, {4.5, 6.5}}};
  return s;
}

const TrackingMap& gp_map() {
  static const TrackingMap map = [] {
    TrackMapInput in;
    in.site = room();
    in.walks = {survey()};
    return build_tracking_map(in, TrackMapKind::Gp, {Component::F});
  }();
  return map;
}

// Odometry that drifts: a heading bias four times the Kok-Solin model's, so dead reckoning is
// metres off after a minute.
Odometry drifting(const Walk& w, std::uint64_t seed) {
  OdometryParams p;
  p.heading_bias_rad_s = 0.02;
  p.seed = seed;
  return truth_noise_odometry(w, p);
}

TEST(TrackingMap, LooksUpTheWalkableArea) {
  const TrackingMap& map = gp_map();
  EXPECT_TRUE(map.walkable(2.0, 2.0));
  EXPECT_FALSE(map.walkable(5.0, 6.0));    // the obstacle
  EXPECT_FALSE(map.walkable(11.0, 2.0));   // outside the room
  EXPECT_FALSE(map.walkable(std::nan(""), 2.0));
  ASSERT_EQ(map.layers().size(), 1u);
  const int c = map.cell(3.3, 4.4);
  ASSERT_GE(c, 0);
  EXPECT_NEAR(map.layers()[0].mean_ut[static_cast<std::size_t>(c)], field(3.3, 4.4), 1.5);
  EXPECT_GT(map.correlation_length_m, 0.2);
  EXPECT_LT(map.correlation_length_m, 3.0);
}

TEST(ParticleFilter, StaysOnTheLoopWhereDeadReckoningDrifts) {
  const Walk w = loop();
  const TrackResult r = track_walk(w, drifting(w, 1), gp_map(), TrackOptions{});
  ASSERT_GT(r.summary.n, 50);
  EXPECT_GT(r.dead_reckoning.mean_m, 1.5) << "the odometry must drift for the test to mean anything";
  EXPECT_LT(r.summary.mean_m, 0.5);
  EXPECT_LT(r.summary.p90_m, 0.8);
  EXPECT_EQ(r.lost_events, 0);
  EXPECT_GT(r.filter_updates, 50);
  for (const TrackEpoch& e : r.epochs) {
    EXPECT_TRUE(std::isfinite(e.estimate.x) && std::isfinite(e.estimate.y));
    EXPECT_TRUE(gp_map().walkable(e.estimate.x, e.estimate.y) || e.error_m < 0.5) << e.t;
  }
}

TEST(ParticleFilter, FindsTheLoopFromAnUnknownStart) {
  const Walk w = loop();
  TrackOptions o;
  o.global = true;
  o.filter.particles = 20000;
  const TrackResult r = track_walk(w, drifting(w, 2), gp_map(), o);
  ASSERT_TRUE(r.converged_s.has_value()) << "mean " << r.summary.mean_m;
  EXPECT_LT(*r.converged_s, 30.0);
  EXPECT_LT(r.summary.median_m, 0.5);
}

TEST(ParticleFilter, EveryParticleStaysInTheWalkableArea) {
  const Walk w = loop();
  const Odometry odo = drifting(w, 3);
  ParticleFilter pf(gp_map(), TrackerParams{});
  pf.init_known({1, 1, 0}, 0.1, 0.05);
  for (std::size_t i = 0; i < w.samples.size(); ++i) {
    pf.step(odo.steps[i], w.samples[i].components());
    if (i % 50 != 0) continue;
    for (std::size_t k = 0; k < pf.particles().size(); ++k) {
      if (pf.weights()[k] > 0) {
        ASSERT_TRUE(gp_map().walkable(pf.particles()[k].x, pf.particles()[k].y)) << i;
      }
    }
  }
}

TEST(ParticleFilter, NaNReadingsAndOdometryNeverMakeANaNEstimate) {
  const Walk w = loop();
  Odometry odo = drifting(w, 4);
  ParticleFilter pf(gp_map(), TrackerParams{});
  pf.init_known({1, 1, 0}, 0.1, 0.05);
  ComponentValues nan_reading;
  nan_reading.fill(std::numeric_limits<double>::quiet_NaN());
  for (std::size_t i = 0; i < w.samples.size(); ++i) {
    OdometryStep s = odo.steps[i];
    if (i % 7 == 0) s.forward_m = std::numeric_limits<double>::quiet_NaN();
    pf.step(s, i % 3 == 0 ? nan_reading : w.samples[i].components());
    const TrackEstimate e = pf.estimate();
    ASSERT_TRUE(std::isfinite(e.x) && std::isfinite(e.y) && std::isfinite(e.spread_m)) << i;
  }
}

TEST(ParticleFilter, SaysItIsLostInAnotherBuilding) {
  // The same walk, but every reading 15 uT off the map: nothing on the map explains it.
  const Walk w = loop(15.0);
  const TrackResult r = track_walk(w, drifting(w, 5), gp_map(), TrackOptions{});
  EXPECT_GT(r.lost_events, 0);
  bool reported = false;
  for (const TrackEpoch& e : r.epochs) reported = reported || e.estimate.lost;
  EXPECT_TRUE(reported);
}

TEST(ParticleFilter, ASeedRepeatsItself) {
  const Walk w = loop();
  const Odometry odo = drifting(w, 6);
  TrackOptions o;
  o.filter.seed = 42;
  const TrackResult a = track_walk(w, odo, gp_map(), o);
  const TrackResult b = track_walk(w, odo, gp_map(), o);
  ASSERT_EQ(a.epochs.size(), b.epochs.size());
  for (std::size_t i = 0; i < a.epochs.size(); ++i) {
    EXPECT_EQ(a.epochs[i].estimate.x, b.epochs[i].estimate.x);
    EXPECT_EQ(a.epochs[i].estimate.y, b.epochs[i].estimate.y);
  }
  o.filter.seed = 43;
  const TrackResult c = track_walk(w, odo, gp_map(), o);
  EXPECT_NE(a.epochs.back().estimate.x, c.epochs.back().estimate.x);
}

TEST(ParticleFilter, RefusesWhatItCannotTrack) {
  const Walk w = loop();
  Odometry odo = drifting(w, 7);
  odo.steps.pop_back();
  EXPECT_THROW(track_walk(w, odo, gp_map(), TrackOptions{}), std::invalid_argument);
  // A walk that starts outside the map.
  std::vector<Point2> outside{{20, 20}, {25, 20}};
  const Walk far = walk_along(outside, 1.0, 3);
  EXPECT_THROW(track_walk(far, drifting(far, 1), gp_map(), TrackOptions{}), std::invalid_argument);
  TrackerParams few;
  few.particles = 5;
  EXPECT_THROW(ParticleFilter(gp_map(), few), std::invalid_argument);
}

TEST(TrackingMap, CellsAndIdwMapsTrackToo) {
  TrackMapInput in;
  in.site = room();
  in.walks = {survey()};
  const Walk w = loop();
  for (TrackMapKind k : {TrackMapKind::Cells, TrackMapKind::Idw}) {
    const TrackingMap map = build_tracking_map(in, k, {Component::F});
    const TrackResult r = track_walk(w, drifting(w, 8), map, TrackOptions{});
    EXPECT_LT(r.summary.mean_m, 1.0) << track_map_key(k);
    EXPECT_LT(r.summary.mean_m, r.dead_reckoning.mean_m) << track_map_key(k);
  }
}

}  // namespace
}  // namespace lodestone
