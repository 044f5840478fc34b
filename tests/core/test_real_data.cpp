// Real data: the Kok-Solin "eight" walk (iPad, ARKit ground truth). Database from the first half by
// 0.25 m binning, queries every 5th sample of the second half, component F, sigma 1 uT - the
// dataset README's sanity setting - and the paper's sigma 2 uT. A broken kernel (sign, square,
// underflow) or broken binning lands at the centroid baseline or worse.
#include <gtest/gtest.h>

#include <cstdio>

#include "fingerprint/db_builder.h"
#include "fingerprint/evaluation.h"
#include "io/walk_csv.h"

using namespace lodestone;

namespace {

struct Split {
  Walk first, second;
};

Split split_eight() {
  const Walk w = read_walk_csv(std::string(LODESTONE_DATASETS) + "/kok-solin-1d-magslam/eight.csv");
  Split s;
  const size_t half = w.samples.size() / 2;
  for (size_t i = 0; i < w.samples.size(); ++i) {
    Walk& part = i < half ? s.first : s.second;
    part.samples.push_back(w.samples[i]);
    part.poses.push_back(w.poses[i]);
  }
  return s;
}

double centroid_baseline(const FingerprintDb& db, const Walk& q) {
  Point2 c{0, 0};
  for (size_t i = 0; i < db.size(); ++i) c = {c.x + db.x(i) / db.size(), c.y + db.y(i) / db.size()};
  double e = 0;
  size_t n = 0;
  for (size_t i = 0; i < q.samples.size(); i += 5, ++n) e += distance(c, q.poses[i]);
  return e / static_cast<double>(n);
}

}  // namespace

TEST(RealData, KokSolinEightFingerprintingOnF) {
  const Split s = split_eight();
  ASSERT_EQ(s.first.samples.size() + s.second.samples.size(), 466u);
  Site site;
  BinningParams bp;
  bp.cell_m = 0.25;
  const auto fps = bin_walks({&s.first}, site, bp);
  const FingerprintDb db(fps, site);
  ASSERT_GT(db.size(), 20u);
  Walk queries = s.second;
  // Every 5th sample: 0.5 s apart at 10 Hz.
  RouteOptions ro;
  ro.every_s = 0.45;
  for (double sigma : {1.0, 2.0}) {
    LocalizerParams p;
    p.model.components = ComponentSet::F;
    p.model.sigma_ut = sigma;
    p.method = EstimateMethod::WeightedMean;
    const auto r = evaluate_route(db, p, queries, site, ro);
    const double baseline = centroid_baseline(db, queries);
    std::printf("kok-solin eight, F, sigma %.1f uT: %zu queries, mean %.2f m, median %.2f m, <1 m %.1f %%, "
                "centroid baseline %.2f m\n",
                sigma, r.summary.n, r.summary.mean_m, r.summary.median_m, r.summary.within_1m_pct, baseline);
    EXPECT_GT(r.summary.n, 40u);
    EXPECT_LT(r.summary.mean_m, 0.8 * baseline);
    EXPECT_LT(r.summary.mean_m, 1.3);
  }
}
