#include "gpmap/gp_site_map.h"

#include <bit>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "gpmap/gp_raster.h"

namespace lodestone {

namespace {

// Raise when the fit (gp_fit.cpp) or the observations' meaning changes, so cached fits made by an
// older build are refitted instead of reused.
constexpr std::uint64_t kGpInputHashVersion = 1;

// Walk readings for a site's map: one per 0.1 s keeps a 10 Hz walk whole and thins faster sensors,
// whose neighbouring readings add cost but little information.
constexpr double kWalkEveryS = 0.1;

struct Fnv1a {
  std::uint64_t h = 14695981039346656037ULL;
  void byte(unsigned char b) {
    h ^= b;
    h *= 1099511628211ULL;
  }
  // Little-endian bytes whatever the machine, so the hash stored in a project file means the same
  // on every platform.
  void u64(std::uint64_t v) {
    for (int i = 0; i < 8; ++i) byte(static_cast<unsigned char>(v >> (8 * i)));
  }
  void f64(double v) {
    if (v == 0.0) v = 0.0;   // -0 and +0 are the same input
    u64(std::bit_cast<std::uint64_t>(v));
  }
};

}  // namespace

GpInput gp_input_for_site(const SiteData& sd, Component c) {
  GpInput fps = gp_input_from_fingerprints(sd.fingerprints, c);
  if (fps.obs.size() >= 3) return fps;
  return gp_input_from_walks(sd.walks, c, kWalkEveryS);
}

SiteGpMap build_site_gp_map(const SiteData& sd, Component c, const GpHyper* known) {
  const GpInput in = gp_input_for_site(sd, c);
  validate_gp_input(in);
  SiteGpMap out;
  if (known) {
    out.fit.hyper = *known;
  } else {
    out.fit = fit_gp(in);
  }
  out.map = GpFieldMap(in, out.fit.hyper);
  return out;
}

std::uint64_t gp_input_hash(const GpInput& in) {
  Fnv1a f;
  f.u64(kGpInputHashVersion);
  f.u64(static_cast<std::uint64_t>(in.component));
  f.f64(in.reading_sd_ut);
  f.u64(static_cast<std::uint64_t>(static_cast<std::int64_t>(in.groups)));
  f.u64(in.obs.size());
  for (const GpObservation& o : in.obs) {
    f.f64(o.x);
    f.f64(o.y);
    f.f64(o.value);
    f.f64(o.extra_var);
    f.u64(static_cast<std::uint64_t>(static_cast<std::int64_t>(o.group)));
    f.f64(o.t);
  }
  return f.h;
}

namespace {

// Position-only fingerprints (F mean kept) of the finite positions: what the area mask needs, without
// copying raw samples, and without positions no grid can hold.
std::vector<Fingerprint> surveyed_positions(const std::vector<Point2>& pts, const std::vector<double>& f) {
  std::vector<Fingerprint> out;
  for (size_t i = 0; i < pts.size(); ++i) {
    if (!std::isfinite(pts[i].x) || !std::isfinite(pts[i].y) || !std::isfinite(f[i])) continue;
    Fingerprint fp;
    fp.position = pts[i];
    fp.mean.fill(std::numeric_limits<double>::quiet_NaN());
    fp.mean[static_cast<int>(Component::F)] = f[i];
    out.push_back(std::move(fp));
  }
  return out;
}

std::vector<Point2> walkable_grid(const Site& site, const std::vector<Fingerprint>& surveyed, double spacing) {
  if (!(spacing > 0.0) || !std::isfinite(spacing)) throw std::invalid_argument("the grid spacing must be positive");
  const RasterParams params;
  Bounds b;
  if (!site.rooms.empty()) {
    for (const auto& room : site.rooms)
      for (const auto& p : room.outline) b.extend(p);
  } else {
    for (const auto& fp : surveyed) b.extend(fp.position);
    if (b.valid) {
      b.extend({b.min_x - params.idw_radius_m, b.min_y - params.idw_radius_m});
      b.extend({b.max_x + params.idw_radius_m, b.max_y + params.idw_radius_m});
    }
  }
  std::vector<Point2> out;
  if (!b.valid) return out;
  const double gx = site.grid_origin.x, gy = site.grid_origin.y;
  const double i0 = std::floor((b.min_x - gx) / spacing), i1 = std::floor((b.max_x - gx) / spacing);
  const double j0 = std::floor((b.min_y - gy) / spacing), j1 = std::floor((b.max_y - gy) / spacing);
  constexpr double kMaxCells = 16.0 * 1024 * 1024;
  if (!((i1 - i0 + 1) * (j1 - j0 + 1) <= kMaxCells))
    throw std::invalid_argument("the grid is too large for the site: choose a larger spacing");
  const GpMapArea area(site, surveyed, Component::F, params);
  for (double j = j0; j <= j1; ++j)
    for (double i = i0; i <= i1; ++i) {
      const Point2 c{gx + (i + 0.5) * spacing, gy + (j + 0.5) * spacing};
      if (area.contains(c)) out.push_back(c);
    }
  return out;
}

}  // namespace

std::vector<Point2> walkable_points(const Site& site, const std::vector<Fingerprint>& fps, double spacing) {
  std::vector<Point2> pts;
  std::vector<double> f;
  // With rooms the fingerprints play no part in the mask.
  if (site.rooms.empty())
    for (const auto& fp : fps) {
      pts.push_back(fp.position);
      f.push_back(value(fp.mean, Component::F));
    }
  return walkable_grid(site, surveyed_positions(pts, f), spacing);
}

std::vector<Point2> site_walkable_points(const SiteData& sd, double spacing) {
  if (!sd.fingerprints.empty() || sd.walks.empty()) return walkable_points(sd.site, sd.fingerprints, spacing);
  std::vector<Point2> pts;
  std::vector<double> f;
  for (const GpObservation& o : gp_input_from_walks(sd.walks, Component::F, kWalkEveryS).obs) {
    pts.push_back({o.x, o.y});
    f.push_back(o.value);
  }
  return walkable_grid(sd.site, surveyed_positions(pts, f), spacing);
}

}  // namespace lodestone
