// Real data, Table XI style: one Indoor Location Competition walk (site 2, floor F8, a phone held
// flat by a walking surveyor, waypoint ground truth) estimated point by point against a database
// binned from the other 23 walks of the same floor; with its route-vs-fingerprint correlation.
// The held-out walk is the one with most route points inside the others' database (chosen by the
// data, not by its result). Bounds: better than the reading-blind answer (the database centroid)
// that a broken kernel or a shuffled database would give.
#include <gtest/gtest.h>

#include <cstdio>
#include <cmath>
#include <filesystem>

#include "fingerprint/db_builder.h"
#include "fingerprint/route_profile.h"
#include "fingerprint/route_table.h"
#include "io/ilc_import.h"

using namespace lodestone;

namespace {

constexpr double kCell = 1.0;    // the paper's survey grid spacing
constexpr double kEvery = 0.5;   // one route point per 0.5 s (about one per 0.6 m of walking)

double centroid_error(const FingerprintDb& db, const EvaluationResult& r) {
  Point2 c{0, 0};
  for (size_t i = 0; i < db.size(); ++i) c = {c.x + db.x(i) / db.size(), c.y + db.y(i) / db.size()};
  double e = 0;
  for (const Point2& t : r.truth) e += distance(t, c);
  return e / static_cast<double>(r.truth.size());
}

}  // namespace

TEST(RealRoute, IlcMallWalkAgainstTheOtherWalksOfItsFloor) {
  const std::filesystem::path dir = std::string(LODESTONE_DATASETS) + "/ilc20-site2-F8";
  if (!std::filesystem::exists(dir)) GTEST_SKIP() << "dataset not found: " << dir;
  const SiteData floor = import_ilc_floor(dir);
  ASSERT_EQ(floor.walks.size(), 24u);
  BinningParams bp;
  bp.cell_m = kCell;

  // The held-out walk: the first path file in name order. It is also the walk with the most route
  // points inside the others' database (58 of 58 within one cell at 0.5 s; every other walk has
  // fewer or leaves the covered area), found once over all 24 and fixed here to keep the test fast.
  size_t best = 0;
  for (size_t k = 0; k < floor.walks.size(); ++k)
    if (floor.walks[k].name == "5dd4da9cd48f840006f144e0") best = k;
  ASSERT_EQ(floor.walks[best].name, "5dd4da9cd48f840006f144e0");
  const Walk& route = floor.walks[best];
  std::vector<const Walk*> others;
  for (size_t j = 0; j < floor.walks.size(); ++j)
    if (j != best) others.push_back(&floor.walks[j]);
  const FingerprintDb db(bin_walks(others, floor.site, bp), floor.site);

  RouteTableOptions ro;
  ro.every_s = kEvery;
  const RouteTable t = evaluate_route_table(db, route, floor.site, ro);
  RouteProfileOptions po;
  po.max_distance_m = kCell;
  po.every_s = kEvery;
  const RouteProfile prof = route_profile(db, route, po);
  ASSERT_TRUE(t.global[0].result) << t.global[0].error;
  const double baseline = centroid_error(db, *t.global[0].result);
  std::printf("ILC site2 F8: route %s (%zu samples, %.0f s) against %zu fingerprints at %.1f m from %zu walks\n",
              route.name.c_str(), route.samples.size(), route.duration(), db.size(), kCell, others.size());
  const char* names[3] = {"F", "H',Z'", "X',Y',Z'"};
  for (size_t i = 0; i < 3; ++i) {
    const RouteColumn& c = t.global[i];
    if (!c.result) {
      std::printf("  %-9s no result: %s\n", names[i], c.error.c_str());
      continue;
    }
    const ErrorSummary& s = c.result->summary;
    std::printf("  %-9s n %zu, mean %.1f m, median %.1f m, min %.1f m, max %.1f m, <1 m %.1f %%\n",
                names[i], s.n, s.mean_m, s.median_m, s.min_m, s.max_m, s.within_1m_pct);
  }
  auto r = [&](Component c) {
    const auto& v = prof.correlation[static_cast<size_t>(c)];
    return v ? *v : std::nan("");
  };
  std::printf("  centroid baseline %.1f m; correlation route vs fingerprint (%zu points within %.1f m, %zu farther): "
              "X' %.2f, Y' %.2f, Z' %.2f, F %.2f, H' %.2f\n",
              baseline, prof.points.size(), kCell, prof.skipped_far, r(Component::Xs), r(Component::Ys), r(Component::Zs),
              r(Component::F), r(Component::Hs));
  EXPECT_FALSE(t.rooms_available);  // a mall floor without rooms: Table XI's right half is N/A
  EXPECT_GT(t.global[0].result->summary.n, 50u);
  EXPECT_GT(prof.points.size(), 50u);
  // F is heading-invariant: a working kernel beats the reading-blind centroid answer (measured 69.1 m
  // against 79.0 m), which a uniform or NaN posterior would return exactly.
  EXPECT_LT(t.global[0].result->summary.mean_m, 0.95 * baseline);
  // No bound on the correlation: on this floor the same place read on different days disagrees
  // (route-vs-fingerprint r of F is -0.17 here, between -0.73 and 0.76 over the 24 walks), which is
  // what limits global localization on it; the numbers are printed for the report.
  for (const auto& v : prof.correlation)
    if (v) {
      EXPECT_LE(std::abs(*v), 1.0 + 1e-12);
    }
}
