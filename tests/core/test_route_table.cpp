// Route evaluation (Table XI) and the route-vs-fingerprint correlation (Figure 15) with known
// answers: a route read exactly at the fingerprints is located exactly with three components,
// knowing the room never hurts, Pearson's r on hand-computed series.
#include <gtest/gtest.h>

#include <cmath>

#include "fingerprint/route_profile.h"
#include "fingerprint/route_table.h"

using namespace lodestone;

namespace {

// 6 x 4 grid at 1 m; X' and Y' grow with x and y (distinct everywhere), Z' and F repeat. Rooms:
// "west" x < 3, "east" x >= 3.
Vec3 field_at(double x, double y) { return {10.0 + 3.0 * x, 5.0 + 4.0 * y, -40.0 + std::sin(x + y)}; }

struct Grid {
  Site site;
  std::vector<Fingerprint> fps;
};

Grid make_grid() {
  Grid g;
  g.site.name = "grid";
  g.site.rooms = {{"west", {{-0.5, -0.5}, {2.5, -0.5}, {2.5, 3.5}, {-0.5, 3.5}}},
                  {"east", {{2.5, -0.5}, {5.5, -0.5}, {5.5, 3.5}, {2.5, 3.5}}}};
  for (int ix = 0; ix < 6; ++ix)
    for (int iy = 0; iy < 4; ++iy) {
      Fingerprint f;
      f.position = {double(ix), double(iy)};
      f.room = ix < 3 ? "west" : "east";
      f.mean = compute_components(field_at(ix, iy));
      f.sample_count = 1;
      g.fps.push_back(f);
    }
  return g;
}

// A walk visiting fingerprints in a snake, one sample per visit, read exactly (offset by noise).
Walk snake_walk(double noise_ut) {
  Walk w;
  w.name = "snake";
  double t = 0;
  int k = 0;
  for (int iy = 0; iy < 4; ++iy)
    for (int j = 0; j < 6; ++j, ++k) {
      const int ix = iy % 2 ? 5 - j : j;
      RawSample s;
      s.t = t;
      const double n = noise_ut * ((k % 3) - 1);  // -n, 0, +n: deterministic
      s.mag = field_at(ix, iy) + Vec3(n, -n, n);
      w.samples.push_back(s);
      w.poses.push_back({double(ix), double(iy)});
      t += 1.0;
    }
  return w;
}

}  // namespace

TEST(Pearson, KnownAnswers) {
  EXPECT_NEAR(*pearson_correlation({1, 2, 3, 4}, {2, 4, 6, 8}), 1.0, 1e-15);
  EXPECT_NEAR(*pearson_correlation({1, 2, 3, 4}, {8, 6, 4, 2}), -1.0, 1e-15);
  EXPECT_NEAR(*pearson_correlation({1, 2, 3}, {1, 3, 2}), 0.5, 1e-15);  // sab 1, saa 2, sbb 2
  EXPECT_FALSE(pearson_correlation({1, 2, 3}, {5, 5, 5}).has_value());  // constant: undefined
  EXPECT_FALSE(pearson_correlation({1, 2}, {1, 2}).has_value());
  EXPECT_FALSE(pearson_correlation({1, 2, 3}, {1, 2}).has_value());
  // 48 uT with 1 nT steps: the two-pass form keeps the digits a sum of squares would lose.
  std::vector<double> a, b;
  for (int i = 0; i < 100; ++i) {
    a.push_back(48.0 + 1e-3 * i);
    b.push_back(48.0 + 1e-3 * i + (i % 2 ? 1e-4 : -1e-4));
  }
  EXPECT_GT(*pearson_correlation(a, b), 0.999);
  EXPECT_LT(*pearson_correlation(a, b), 1.0);
}

TEST(RouteTable, ExactReadingsAreLocatedExactlyWithThreeComponents) {
  const Grid g = make_grid();
  const FingerprintDb db(g.fps, g.site);
  RouteTableOptions o;
  o.sigma_ut = 0.05;  // 1 uT between neighbours is 20 sigma: the posterior sits on one cell
  const RouteTable t = evaluate_route_table(db, snake_walk(0.0), g.site, o);
  EXPECT_EQ(t.walk_name, "snake");
  ASSERT_TRUE(t.rooms_available);
  for (const auto* cols : {&t.global, &t.room_known})
    for (const RouteColumn& c : *cols) ASSERT_TRUE(c.result.has_value()) << c.error;
  const EvaluationResult& xyz = *t.global[2].result;
  EXPECT_EQ(xyz.summary.n, 24u);
  EXPECT_NEAR(xyz.summary.max_m, 0.0, 1e-9);
  EXPECT_DOUBLE_EQ(xyz.summary.within_1m_pct, 100.0);
  EXPECT_DOUBLE_EQ(*xyz.summary.room_pct, 100.0);
  EXPECT_EQ(xyz.params.model.components, ComponentSet::XYZ);
  EXPECT_EQ(t.room_known[2].result->params.model.components, ComponentSet::XYZ);
  // The route order is kept: point 6 of the snake is (5, 1).
  EXPECT_EQ(xyz.truth[6], (Point2{5, 1}));
  EXPECT_NEAR(xyz.estimates[6].x, 5.0, 1e-9);
  // With the room known every estimate stays in the true room, so the room rate is 100 % and the
  // mean error cannot exceed the global one.
  for (size_t i = 0; i < 3; ++i) {
    const auto& gl = t.global[i].result->summary;
    const auto& rk = t.room_known[i].result->summary;
    EXPECT_LE(rk.mean_m, gl.mean_m + 1e-12) << i;
    EXPECT_DOUBLE_EQ(*rk.room_pct, 100.0) << i;
  }
}

TEST(RouteTable, NoiseAndFewerComponentsCostAccuracy) {
  const Grid g = make_grid();
  const FingerprintDb db(g.fps, g.site);
  RouteTableOptions o;  // sigma 2 uT, the paper's
  const RouteTable t = evaluate_route_table(db, snake_walk(1.0), g.site, o);
  const double f = t.global[0].result->summary.mean_m, xyz = t.global[2].result->summary.mean_m;
  EXPECT_GT(f, xyz);  // F alone repeats over the grid; X', Y' do not
  EXPECT_GT(xyz, 0.0);
  // Equation (8) at sigma 2 with 3-4 uT between neighbours blurs but stays near: under one cell.
  EXPECT_LT(xyz, 1.0);
}

TEST(RouteTable, MissingRoomsAndGravityAreReportedPerColumn) {
  Grid g = make_grid();
  for (auto& f : g.fps) f.room.clear();
  g.site.rooms.clear();
  // A database with tilt-compensated components and a walk without gravity: H/Z has no query.
  for (auto& f : g.fps) f.mean = compute_components(field_at(f.position.x, f.position.y), Vec3(0, 0, 1));
  const FingerprintDb db(g.fps, g.site);
  const RouteTable t = evaluate_route_table(db, snake_walk(0.0), g.site, {});
  EXPECT_FALSE(t.rooms_available);
  EXPECT_TRUE(t.global[0].result.has_value());
  EXPECT_FALSE(t.global[1].result.has_value());
  EXPECT_FALSE(t.global[1].error.empty());
  for (const RouteColumn& c : t.room_known) {
    EXPECT_FALSE(c.result.has_value());
    EXPECT_NE(c.error.find("no rooms"), std::string::npos);
  }
  EXPECT_THROW(evaluate_route_table(FingerprintDb(), snake_walk(0.0), g.site, {}), std::invalid_argument);
}

TEST(RouteProfile, MatchesTheNearestFingerprintAndCorrelates) {
  const Grid g = make_grid();
  const FingerprintDb db(g.fps, g.site);
  Walk w = snake_walk(0.0);
  // Shift the ground truth by 0.3 m: the nearest fingerprint is still the visited one.
  for (auto& p : w.poses) p.x += 0.3;
  RouteProfileOptions o;
  o.max_distance_m = 0.5;
  const RouteProfile prof = route_profile(db, w, o);
  ASSERT_EQ(prof.points.size(), 24u);
  EXPECT_EQ(prof.skipped_far, 0u);
  EXPECT_NEAR(prof.points[1].along_m, 1.0, 1e-12);  // (0.3,0) -> (1.3,0)
  EXPECT_NEAR(prof.points[6].along_m, 6.0, 1e-12);  // 5 m east, 1 m north
  EXPECT_EQ(db.position(prof.points[6].fingerprint), (Point2{5, 1}));
  // Readings equal the fingerprints: every component correlates perfectly (Z' varies with sin).
  for (Component c : {Component::Xs, Component::Ys, Component::Zs, Component::F})
    EXPECT_NEAR(*prof.correlation[static_cast<size_t>(c)], 1.0, 1e-12);
  EXPECT_NEAR(*prof.mean_xyz_correlation, 1.0, 1e-12);
  std::vector<double> a, r, f;
  prof.series(Component::Xs, a, r, f);
  ASSERT_EQ(a.size(), 24u);
  EXPECT_DOUBLE_EQ(r[6], f[6]);
  // Farther than max_distance_m from every fingerprint: dropped and counted.
  for (auto& p : w.poses) p.y += 0.45;  // now 0.54 m from the nearest
  const RouteProfile far = route_profile(db, w, o);
  EXPECT_TRUE(far.points.empty());
  EXPECT_EQ(far.skipped_far, 24u);
  EXPECT_FALSE(far.mean_xyz_correlation.has_value());
}

TEST(RouteProfile, NoisyRouteCorrelatesLess) {
  const Grid g = make_grid();
  const FingerprintDb db(g.fps, g.site);
  const RouteProfile exact = route_profile(db, snake_walk(0.0), {});
  const RouteProfile noisy = route_profile(db, snake_walk(1.5), {});
  ASSERT_TRUE(noisy.correlation[static_cast<size_t>(Component::Zs)]);
  // Z' spans only +-1 uT: 1.5 uT of noise drowns most of it; X' spans 15 uT and barely notices.
  EXPECT_LT(*noisy.correlation[static_cast<size_t>(Component::Zs)], 0.7);
  EXPECT_GT(*noisy.correlation[static_cast<size_t>(Component::Xs)], 0.95);
  EXPECT_LT(*noisy.mean_xyz_correlation, *exact.mean_xyz_correlation);
}
