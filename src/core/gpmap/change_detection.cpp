#include "gpmap/change_detection.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>
#include <unordered_map>

#include "gpmap/gp_exact.h"
#include "gpmap/gp_model.h"
#include "gpmap/gp_observations.h"

namespace lodestone {

namespace {

double median(std::vector<double> v) {
  const size_t mid = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + static_cast<long>(mid), v.end());
  const double upper = v[mid];
  if (v.size() % 2 == 1) return upper;
  return 0.5 * (upper + *std::max_element(v.begin(), v.begin() + static_cast<long>(mid)));
}

void validate(const std::vector<ChangeReading>& readings) {
  size_t bad = 0;
  for (const auto& r : readings)
    if (!std::isfinite(r.x) || !std::isfinite(r.y) || !std::isfinite(r.value) || !std::isfinite(r.known_var) ||
        r.known_var < 0)
      ++bad;
  if (bad > 0)
    throw GpError(std::to_string(bad) + " of " + std::to_string(readings.size()) +
                  " readings have a non-finite position, value or variance; changes need finite ones");
  // The offset is the readings' median residual: fewer than 3 readings would be compared mostly
  // with themselves.
  if (readings.size() < 3)
    throw GpError("change detection needs at least 3 readings with a position, got " + std::to_string(readings.size()));
}

struct UnionFind {
  std::vector<size_t> parent;
  explicit UnionFind(size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), size_t{0}); }
  size_t find(size_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  }
  void join(size_t a, size_t b) { parent[find(a)] = find(b); }
};

// Single linkage of the points: two are in one group when a chain of points, each within link of
// the next, joins them. Buckets of the link size, so each point looks at 9 buckets only.
std::vector<size_t> single_linkage(const std::vector<Point2>& pts, double link) {
  auto key = [link](const Point2& p, int dx, int dy) {
    return (static_cast<long long>(std::floor(p.x / link) + dx) << 32) ^
           (static_cast<long long>(std::floor(p.y / link) + dy) & 0xffffffffLL);
  };
  std::unordered_map<long long, std::vector<size_t>> buckets;
  for (size_t i = 0; i < pts.size(); ++i) buckets[key(pts[i], 0, 0)].push_back(i);
  UnionFind uf(pts.size());
  const double link2 = link * link * (1 + 1e-9);   // grid neighbours exactly link apart are linked
  for (size_t i = 0; i < pts.size(); ++i)
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy) {
        const auto it = buckets.find(key(pts[i], dx, dy));
        if (it == buckets.end()) continue;
        for (size_t j : it->second) {
          if (j <= i) continue;
          const double ex = pts[i].x - pts[j].x, ey = pts[i].y - pts[j].y;
          if (ex * ex + ey * ey <= link2) uf.join(i, j);
        }
      }
  std::vector<size_t> group(pts.size());
  for (size_t i = 0; i < pts.size(); ++i) group[i] = uf.find(i);
  return group;
}

std::vector<ChangeReading> from_input(const GpInput& in, bool means) {
  std::vector<ChangeReading> out;
  out.reserve(in.obs.size());
  for (const auto& o : in.obs) out.push_back({o.x, o.y, o.value, o.extra_var, o.t, means && o.extra_var > 0});
  return out;
}

}  // namespace

std::vector<ChangeReading> change_readings_from_fingerprints(const std::vector<Fingerprint>& fps, Component c) {
  // Only fingerprints with two or more samples carry the variance of their mean (extra_var > 0);
  // the others are single samples and keep the model's one-sample noise.
  return from_input(gp_input_from_fingerprints(fps, c), true);
}

std::vector<ChangeReading> change_readings_from_walk(const Walk& walk, Component c, double every_s) {
  return from_input(gp_input_from_walks({walk}, c, every_s), false);
}

ChangeResult detect_changes(const GpFieldMap& map, const std::vector<ChangeReading>& readings, const ChangeOptions& o) {
  if (!(o.threshold_z > 0.0) || !std::isfinite(o.threshold_z))
    throw std::invalid_argument("the z threshold must be a positive number");
  if (o.min_readings < 1) throw std::invalid_argument("a region needs at least 1 reading");
  if (!(o.mapped_sd_share > 0.0)) throw std::invalid_argument("the mapped sd share must be positive");
  validate(readings);
  const GpHyper& h = map.hyper();
  std::vector<Point2> pts;
  pts.reserve(readings.size());
  for (const auto& r : readings) pts.push_back({r.x, r.y});
  const std::vector<GpPrediction> pred = map.predict_many(pts, true);

  ChangeResult res;
  std::vector<double> resid(readings.size());
  std::vector<bool> mapped(readings.size());
  std::vector<double> mapped_resid;
  for (size_t i = 0; i < readings.size(); ++i) {
    resid[i] = readings[i].value - pred[i].mean_ut;
    mapped[i] = pred[i].sd_ut <= o.mapped_sd_share * h.signal_sd_ut;
    if (mapped[i]) mapped_resid.push_back(resid[i]);
  }
  res.n = static_cast<int>(mapped_resid.size());
  res.unmapped = static_cast<int>(readings.size()) - res.n;
  // A recording's own sensor offset (another phone, a calibration drift) shifts all its readings
  // alike; a change of the building shifts a few. The median residual is the offset, not a change.
  res.offset_ut = o.remove_offset && !mapped_resid.empty() ? median(mapped_resid) : 0.0;
  const double sample_var = h.reading_sd_ut * h.reading_sd_ut;
  res.z.resize(readings.size());
  std::vector<size_t> flagged;
  for (size_t i = 0; i < readings.size(); ++i) {
    const ChangeReading& r = readings[i];
    if (!mapped[i]) {
      res.z[i] = std::numeric_limits<double>::quiet_NaN();
      continue;
    }
    // gp_reading_var: the field's variance, the model's noise and the reading's position error
    // through the field's gradient; a mean of many samples does not carry the one-sample noise.
    const double var = gp_reading_var(h, pred[i]) - (r.is_mean ? sample_var : 0.0) + r.known_var;
    res.z[i] = (resid[i] - res.offset_ut) / std::sqrt(var);
    if (std::abs(res.z[i]) > o.threshold_z) flagged.push_back(i);
  }
  res.flagged_pct = res.n > 0 ? 100.0 * static_cast<double>(flagged.size()) / static_cast<double>(res.n) : 0.0;

  // Flagged readings closer than a length-scale see the same feature of the field (the map's
  // errors there are correlated), so they are one change; the 1 m floor joins the neighbouring
  // cells of a 1 m survey grid even where the map's length-scale is shorter.
  res.link_m = std::max(1.0, h.length_scale_m);
  std::vector<Point2> fpts;
  for (size_t i : flagged) fpts.push_back(pts[i]);
  const std::vector<size_t> group = single_linkage(fpts, res.link_m);
  std::unordered_map<size_t, std::vector<size_t>> members;   // group -> indices into flagged
  for (size_t k = 0; k < flagged.size(); ++k) members[group[k]].push_back(k);
  for (const auto& [g, ks] : members) {
    if (static_cast<int>(ks.size()) < o.min_readings) continue;
    ChangeRegion reg;
    reg.n = static_cast<int>(ks.size());
    double sx = 0, sy = 0, sd = 0;
    for (size_t k : ks) {
      const size_t i = flagged[k];
      sx += pts[i].x;
      sy += pts[i].y;
      sd += resid[i] - res.offset_ut;
      reg.max_abs_z = std::max(reg.max_abs_z, std::abs(res.z[i]));
    }
    reg.centre = {sx / reg.n, sy / reg.n};
    reg.mean_delta_ut = sd / reg.n;
    reg.radius_m = 0.5 * res.link_m;
    for (size_t k : ks) reg.radius_m = std::max(reg.radius_m, distance(reg.centre, pts[flagged[k]]));
    res.regions.push_back(reg);
  }
  std::sort(res.regions.begin(), res.regions.end(), [](const ChangeRegion& a, const ChangeRegion& b) {
    if (a.max_abs_z != b.max_abs_z) return a.max_abs_z > b.max_abs_z;
    return a.n > b.n;
  });
  return res;
}

LiveBandMonitor::LiveBandMonitor(double threshold_z, int k) : threshold_(threshold_z), k_(k) {
  if (!(threshold_z > 0.0) || !std::isfinite(threshold_z))
    throw std::invalid_argument("the z threshold must be a positive number");
  if (k < 1) throw std::invalid_argument("the monitor needs k >= 1 consecutive readings");
}

bool LiveBandMonitor::add(double z) {
  if (std::isnan(z)) return off_band_;
  const bool outside = std::abs(z) > threshold_;
  if (outside == off_band_) {
    run_ = 0;
  } else if (++run_ >= k_) {
    off_band_ = outside;
    run_ = 0;
  }
  return off_band_;
}

void LiveBandMonitor::reset() {
  run_ = 0;
  off_band_ = false;
}

}  // namespace lodestone
