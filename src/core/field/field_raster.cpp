// Cell and inverse-distance rasters of one component, masked to where the site was surveyed.
#include "field/field_raster.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <unordered_map>

namespace lodestone {

Point2 Raster::centre(int col, int row) const {
  return {origin_x + (col + 0.5) * metres_per_pixel, origin_y + (height - row - 0.5) * metres_per_pixel};
}

double Raster::min_value() const {
  double m = std::numeric_limits<double>::quiet_NaN();
  for (float v : values)
    if (std::isfinite(v) && !(m <= v)) m = v;
  return m;
}

double Raster::max_value() const {
  double m = std::numeric_limits<double>::quiet_NaN();
  for (float v : values)
    if (std::isfinite(v) && !(m >= v)) m = v;
  return m;
}

Raster empty_raster(const std::vector<Fingerprint>& fps, const Site& site, const RasterParams& p) {
  if (!(p.metres_per_pixel > 0.0)) throw std::invalid_argument("raster resolution must be positive");
  Bounds b;
  for (const auto& fp : fps) b.extend(fp.position);
  for (const auto& room : site.rooms)
    for (const auto& pt : room.outline) b.extend(pt);
  if (!b.valid) throw std::invalid_argument("nothing to draw: the site has no fingerprints or rooms");
  const double margin = std::max(p.margin_m, site.grid_cell_m / 2.0);
  Raster r;
  r.metres_per_pixel = p.metres_per_pixel;
  r.origin_x = b.min_x - margin;
  r.origin_y = b.min_y - margin;
  r.width = std::max(1, static_cast<int>(std::ceil((b.width() + 2 * margin) / p.metres_per_pixel)));
  r.height = std::max(1, static_cast<int>(std::ceil((b.height() + 2 * margin) / p.metres_per_pixel)));
  constexpr long long kMaxPixels = 64LL * 1024 * 1024;
  if (static_cast<long long>(r.width) * r.height > kMaxPixels)
    throw std::invalid_argument("raster too large: choose a coarser resolution");
  r.values.assign(static_cast<size_t>(r.width) * r.height, std::numeric_limits<float>::quiet_NaN());
  return r;
}

bool masked_out(const Site& site, const RasterParams& p, const Point2& c) {
  if (site.in_obstacle(c)) return true;
  return p.mask_to_rooms && !site.rooms.empty() && site.room_at(c) < 0;
}

Raster cell_raster(const std::vector<Fingerprint>& fps, const Site& site, Component c,
                   const RasterParams& params) {
  Raster r = empty_raster(fps, site, params);
  const double half = site.grid_cell_m / 2.0;
  for (const auto& fp : fps) {
    const double v = value(fp.mean, c);
    if (!std::isfinite(v)) continue;
    const int c0 = std::max(0, static_cast<int>(std::floor((fp.position.x - half - r.origin_x) / r.metres_per_pixel)));
    const int c1 = std::min(r.width - 1, static_cast<int>(std::ceil((fp.position.x + half - r.origin_x) / r.metres_per_pixel)));
    const double top_y = r.origin_y + r.height * r.metres_per_pixel;
    const int r0 = std::max(0, static_cast<int>(std::floor((top_y - fp.position.y - half) / r.metres_per_pixel)));
    const int r1 = std::min(r.height - 1, static_cast<int>(std::ceil((top_y - fp.position.y + half) / r.metres_per_pixel)));
    for (int row = r0; row <= r1; ++row)
      for (int col = c0; col <= c1; ++col) {
        const Point2 p = r.centre(col, row);
        // Obstacle cells are excluded (slashed), even if a fingerprint was taken there before.
        if (std::abs(p.x - fp.position.x) <= half && std::abs(p.y - fp.position.y) <= half && !site.in_obstacle(p))
          r.values[static_cast<size_t>(row) * r.width + col] = static_cast<float>(v);
      }
  }
  return r;
}

IdwInterpolator::IdwInterpolator(const std::vector<Fingerprint>& fps, Component c, double power, double radius_m)
    : radius_(radius_m), power_(power) {
  if (!(radius_m > 0.0)) throw std::invalid_argument("the interpolation radius must be positive");
  for (const auto& fp : fps)
    if (std::isfinite(value(fp.mean, c))) {
      pts_.push_back(fp.position);
      vals_.push_back(value(fp.mean, c));
      buckets_[key(fp.position.x, fp.position.y)].push_back(pts_.size() - 1);
    }
}

long long IdwInterpolator::key(double x, double y) const {
  return (static_cast<long long>(std::floor(x / radius_)) << 32) ^
         (static_cast<long long>(std::floor(y / radius_)) & 0xffffffffLL);
}

double IdwInterpolator::value_at(const Point2& p) const {
  // Buckets on a grid of the radius, so each point looks at 9 buckets only.
  const double r2 = radius_ * radius_;
  double sw = 0, sv = 0;
  for (int dx = -1; dx <= 1; ++dx)
    for (int dy = -1; dy <= 1; ++dy) {
      auto it = buckets_.find(key(p.x + dx * radius_, p.y + dy * radius_));
      if (it == buckets_.end()) continue;
      for (size_t i : it->second) {
        const double ddx = pts_[i].x - p.x, ddy = pts_[i].y - p.y;
        const double d2 = ddx * ddx + ddy * ddy;
        if (d2 > r2) continue;
        if (d2 < 1e-12) return vals_[i];
        const double w = 1.0 / std::pow(d2, power_ / 2.0);
        sw += w;
        sv += w * vals_[i];
      }
    }
  return sw > 0 ? sv / sw : std::numeric_limits<double>::quiet_NaN();
}

Raster idw_raster(const std::vector<Fingerprint>& fps, const Site& site, Component c,
                  const RasterParams& params) {
  Raster r = empty_raster(fps, site, params);
  const IdwInterpolator idw(fps, c, params.idw_power, params.idw_radius_m);
  for (int row = 0; row < r.height; ++row)
    for (int col = 0; col < r.width; ++col) {
      const Point2 p = r.centre(col, row);
      if (masked_out(site, params, p)) continue;
      const double v = idw.value_at(p);
      if (std::isfinite(v)) r.values[static_cast<size_t>(row) * r.width + col] = static_cast<float>(v);
    }
  return r;
}

double scale_bar_length_m(double map_width_m) {
  double best = 1.0;
  for (double decade = 1.0; decade <= 1e4; decade *= 10)
    for (double m : {1.0, 2.0, 5.0})
      if (m * decade <= map_width_m / 5) best = m * decade;
  return best;
}

}  // namespace lodestone
