// Figure 15: route readings against the nearest fingerprint, and their correlation.
#include "fingerprint/route_profile.h"

#include <cmath>
#include <limits>

namespace lodestone {

std::optional<double> pearson_correlation(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size() || a.size() < 3) return std::nullopt;
  const double n = static_cast<double>(a.size());
  double ma = 0, mb = 0;
  for (size_t i = 0; i < a.size(); ++i) {
    ma += a[i];
    mb += b[i];
  }
  ma /= n;
  mb /= n;
  // Two passes about the means: a field of 48 uT varying by 0.1 uT would lose its digits in sums of squares.
  double sab = 0, saa = 0, sbb = 0;
  for (size_t i = 0; i < a.size(); ++i) {
    const double da = a[i] - ma, db = b[i] - mb;
    sab += da * db;
    saa += da * da;
    sbb += db * db;
  }
  if (!(saa > 0) || !(sbb > 0)) return std::nullopt;
  return sab / std::sqrt(saa * sbb);
}

void RouteProfile::series(Component c, std::vector<double>& along, std::vector<double>& route,
                          std::vector<double>& fingerprint) const {
  along.clear();
  route.clear();
  fingerprint.clear();
  for (const RoutePoint& p : points) {
    const double r = value(p.route, c), f = value(p.map, c);
    if (!std::isfinite(r) || !std::isfinite(f)) continue;
    along.push_back(p.along_m);
    route.push_back(r);
    fingerprint.push_back(f);
  }
}

RouteProfile route_profile(const FingerprintDb& db, const Walk& walk, const RouteProfileOptions& options) {
  RouteProfile prof;
  if (db.empty()) return prof;
  double along = 0;
  std::optional<Point2> prev;
  double next_t = -std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < walk.samples.size(); ++i) {
    const std::optional<Point2> truth = walk.position_of_sample(i);
    if (!truth) continue;
    if (prev) along += distance(*prev, *truth);
    prev = truth;
    const double t = walk.samples[i].t;
    if (t < next_t) continue;
    if (options.every_s > 0) next_t = t + options.every_s;
    size_t best = 0;
    double best_d2 = std::numeric_limits<double>::infinity();
    for (size_t k = 0; k < db.size(); ++k) {
      const double dx = db.x(k) - truth->x, dy = db.y(k) - truth->y;
      const double d2 = dx * dx + dy * dy;
      if (d2 < best_d2) {
        best_d2 = d2;
        best = k;
      }
    }
    if (std::sqrt(best_d2) > options.max_distance_m) {
      ++prof.skipped_far;
      continue;
    }
    ComponentValues map{};
    for (int c = 0; c < kComponentCount; ++c) map[static_cast<size_t>(c)] = db.value(best, static_cast<Component>(c));
    prof.points.push_back({t, along, *truth, best, walk.samples[i].components(), map});
  }
  std::vector<double> a, r, f;
  double sum = 0;
  int count = 0;
  for (int c = 0; c < kComponentCount; ++c) {
    const auto comp = static_cast<Component>(c);
    prof.series(comp, a, r, f);
    prof.correlation[static_cast<size_t>(c)] = pearson_correlation(r, f);
  }
  for (Component c : {Component::Xs, Component::Ys, Component::Zs}) {
    if (const auto& v = prof.correlation[static_cast<size_t>(c)]) {
      sum += *v;
      ++count;
    }
  }
  if (count == 3) prof.mean_xyz_correlation = sum / 3.0;
  return prof;
}

}  // namespace lodestone
