// The tracker's lookup grid and its builders from a GP map, a cell map and an IDW map.
#include "tracking/tracking_map.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>

#include "field/field_raster.h"
#include "fingerprint/db_builder.h"
#include "gpmap/gp_fit.h"
#include "gpmap/gp_map.h"
#include "gpmap/gp_observations.h"

namespace lodestone {

namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::nth_element(v.begin(), v.begin() + static_cast<long>(v.size() / 2), v.end());
  return v[v.size() / 2];
}

// Positions of the database: fingerprints, and walk readings with ground truth (one per 0.1 s).
std::vector<Point2> database_positions(const TrackMapInput& in) {
  std::vector<Point2> pts;
  for (const Fingerprint& fp : in.fingerprints)
    if (std::isfinite(fp.position.x) && std::isfinite(fp.position.y)) pts.push_back(fp.position);
  for (const Walk& w : in.walks) {
    double last = -std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < w.samples.size(); ++i) {
      if (w.samples[i].t - last < 0.1) continue;
      if (const auto p = w.position_of_sample(i)) {
        pts.push_back(*p);
        last = w.samples[i].t;
      }
    }
  }
  return pts;
}

// "Near the database": a coarse occupancy grid with a disc of radius `reach` stamped around every
// database position, so the test is one lookup however large the database.
class NearDatabase {
 public:
  NearDatabase(const std::vector<Point2>& pts, double reach) : cell_(std::max(reach / 4.0, 0.05)) {
    Bounds b;
    for (const Point2& p : pts) b.extend(p);
    x0_ = b.min_x - reach - cell_;
    y0_ = b.min_y - reach - cell_;
    nx_ = static_cast<int>(std::ceil((b.width() + 2 * reach) / cell_)) + 3;
    ny_ = static_cast<int>(std::ceil((b.height() + 2 * reach) / cell_)) + 3;
    occ_.assign(static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_), 0);
    const int r = static_cast<int>(std::ceil(reach / cell_));
    for (const Point2& p : pts) {
      const int cx = static_cast<int>((p.x - x0_) / cell_), cy = static_cast<int>((p.y - y0_) / cell_);
      for (int dy = -r; dy <= r; ++dy)
        for (int dx = -r; dx <= r; ++dx) {
          const int x = cx + dx, y = cy + dy;
          if (x < 0 || y < 0 || x >= nx_ || y >= ny_) continue;
          // Cell centre within reach of the point.
          const double ex = x0_ + (x + 0.5) * cell_ - p.x, ey = y0_ + (y + 0.5) * cell_ - p.y;
          if (ex * ex + ey * ey <= reach * reach) occ_[static_cast<std::size_t>(y) * nx_ + x] = 1;
        }
    }
  }
  bool operator()(const Point2& p) const {
    const int x = static_cast<int>(std::floor((p.x - x0_) / cell_)), y = static_cast<int>(std::floor((p.y - y0_) / cell_));
    if (x < 0 || y < 0 || x >= nx_ || y >= ny_) return false;
    return occ_[static_cast<std::size_t>(y) * nx_ + x] != 0;
  }

 private:
  double cell_, x0_ = 0, y0_ = 0;
  int nx_ = 0, ny_ = 0;
  std::vector<std::uint8_t> occ_;
};

std::vector<Fingerprint> cell_fingerprints(const TrackMapInput& in) {
  if (in.walks.empty()) return in.fingerprints;
  std::vector<const Walk*> ptrs;
  for (const Walk& w : in.walks) ptrs.push_back(&w);
  BinningParams bp;
  bp.cell_m = in.cell_m;
  bp.min_samples = 2;  // a cell's sd needs two readings
  return bin_walks(ptrs, in.site, bp);
}

// The spread a reading of component c can have anywhere: the range of the map's means plus a few
// reading sds, so the outlier floor is one over that range.
float value_range(const std::vector<float>& mean, const std::vector<float>& sd) {
  float lo = std::numeric_limits<float>::infinity(), hi = -lo;
  std::vector<double> sds;
  for (std::size_t i = 0; i < mean.size(); ++i) {
    if (!std::isfinite(mean[i])) continue;
    lo = std::min(lo, mean[i]);
    hi = std::max(hi, mean[i]);
    if (i % 16 == 0) sds.push_back(sd[i]);
  }
  if (!(hi >= lo)) return 1.0f;
  return std::max(1.0f, hi - lo + 6.0f * static_cast<float>(median(sds)));
}

struct CellTable {
  double cell = 1.0;
  std::map<std::pair<long long, long long>, const Fingerprint*> by_cell;
  const Fingerprint* at(const Point2& p) const {
    const auto it = by_cell.find({static_cast<long long>(std::floor(p.x / cell)), static_cast<long long>(std::floor(p.y / cell))});
    return it == by_cell.end() ? nullptr : it->second;
  }
};

}  // namespace

std::string_view track_map_key(TrackMapKind k) {
  switch (k) {
    case TrackMapKind::Gp: return "gp";
    case TrackMapKind::Cells: return "cells";
    case TrackMapKind::Idw: return "idw";
  }
  return "gp";
}

std::optional<TrackMapKind> track_map_from_key(std::string_view key) {
  if (key == "gp") return TrackMapKind::Gp;
  if (key == "cells") return TrackMapKind::Cells;
  if (key == "idw") return TrackMapKind::Idw;
  return std::nullopt;
}

TrackingMap::TrackingMap(const Bounds& bounds, double resolution_m, const std::function<bool(const Point2&)>& walkable,
                         std::size_t max_cells) {
  if (!bounds.valid || !(bounds.width() >= 0) || !(bounds.height() >= 0))
    throw std::invalid_argument("tracking map: the area is empty");
  if (!(resolution_m > 0) || !std::isfinite(resolution_m))
    throw std::invalid_argument("tracking map: the resolution must be a positive number of metres");
  res_ = resolution_m;
  const auto cells_at = [&](double r) {
    return (std::floor(bounds.width() / r) + 1.0) * (std::floor(bounds.height() / r) + 1.0);
  };
  while (cells_at(res_) > static_cast<double>(max_cells)) res_ *= 1.25;
  inv_res_ = 1.0 / res_;
  x0_ = bounds.min_x;
  y0_ = bounds.min_y;
  nx_ = static_cast<int>(std::floor(bounds.width() / res_)) + 1;
  ny_ = static_cast<int>(std::floor(bounds.height() / res_)) + 1;
  walkable_.assign(static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_), 0);
  for (int i = 0; i < nx_ * ny_; ++i) walkable_[static_cast<std::size_t>(i)] = walkable(centre(i)) ? 1 : 0;
  rebuild_walkable_list();
}

Point2 TrackingMap::centre(int cell) const {
  return {x0_ + (cell % nx_ + 0.5) * res_, y0_ + (cell / nx_ + 0.5) * res_};
}

void TrackingMap::rebuild_walkable_list() {
  walkable_list_.clear();
  mapped_list_.clear();
  for (int i = 0; i < nx_ * ny_; ++i) {
    if (!walkable_[static_cast<std::size_t>(i)]) continue;
    walkable_list_.push_back(i);
    bool mapped = true;
    for (const TrackingLayer& l : layers_) mapped = mapped && std::isfinite(l.mean_ut[static_cast<std::size_t>(i)]);
    if (mapped) mapped_list_.push_back(i);
  }
}

void TrackingMap::add_layer(Component c, const std::function<void(const std::vector<Point2>&, std::vector<float>&,
                                                                  std::vector<float>&)>& predict) {
  std::vector<Point2> pts;
  pts.reserve(walkable_list_.size());
  for (int i : walkable_list_) pts.push_back(centre(i));
  std::vector<float> mean(pts.size(), kNaN), sd(pts.size(), kNaN);
  predict(pts, mean, sd);
  TrackingLayer layer;
  layer.component = c;
  layer.mean_ut.assign(walkable_.size(), kNaN);
  layer.sd_ut.assign(walkable_.size(), kNaN);
  for (std::size_t k = 0; k < pts.size(); ++k) {
    const auto i = static_cast<std::size_t>(walkable_list_[k]);
    if (std::isfinite(mean[k]) && std::isfinite(sd[k]) && sd[k] > 0) {
      layer.mean_ut[i] = mean[k];
      layer.sd_ut[i] = sd[k];
    }
  }
  layer.value_range_ut = value_range(layer.mean_ut, layer.sd_ut);
  layers_.push_back(std::move(layer));
  rebuild_walkable_list();
}

TrackingMap build_tracking_map(const TrackMapInput& in, TrackMapKind kind, const std::vector<Component>& components,
                               std::string* fallback) {
  if (components.empty()) throw std::invalid_argument("tracking map: no component to map");
  const std::vector<Point2> positions = database_positions(in);
  if (positions.size() < 3) throw std::invalid_argument("the database has fewer than 3 positions to build a map from");

  // GP maps first (their length-scale sets the grid), falling back to cells when one cannot be fitted.
  std::vector<GpFieldMap> gps;
  double corr = in.cell_m;
  if (kind == TrackMapKind::Gp) {
    try {
      corr = std::numeric_limits<double>::infinity();
      for (Component c : components) {
        const GpInput gin = in.walks.empty() ? gp_input_from_fingerprints(in.fingerprints, c)
                                             : gp_input_from_walks(in.walks, c, 0.1);
        const GpFit fit = fit_gp(gin);
        gps.emplace_back(gin, fit.hyper);
        corr = std::min(corr, fit.hyper.length_scale_m);
      }
    } catch (const GpError& e) {
      if (fallback) *fallback = std::string("the GP map could not be fitted (") + e.what() + "), so the cell map is used";
      gps.clear();
      kind = TrackMapKind::Cells;
      corr = in.cell_m;
    }
  }
  std::vector<Fingerprint> cells;
  if (kind != TrackMapKind::Gp) {
    cells = cell_fingerprints(in);
    if (cells.size() < 3) throw std::invalid_argument("the database has fewer than 3 cells to build a map from");
    if (in.walks.empty() && in.site.grid_cell_m > 0) corr = in.site.grid_cell_m;
  }
  corr = std::max(corr, 0.05);

  const bool rooms = !in.site.rooms.empty();
  const double margin = rooms ? 0.0 : std::max(in.margin_m, 2.0 * corr);
  Bounds bounds;
  for (const Point2& p : positions) bounds.extend(p);
  for (const Room& r : in.site.rooms)
    for (const Point2& p : r.outline) bounds.extend(p);
  bounds.min_x -= margin;
  bounds.min_y -= margin;
  bounds.max_x += margin;
  bounds.max_y += margin;
  const NearDatabase near(positions, std::max(in.mapped_reach_m, corr));
  const Site& site = in.site;
  const auto walkable = [&](const Point2& p) {
    if (site.in_obstacle(p)) return false;
    return !rooms || site.room_at(p) >= 0;
  };
  TrackingMap map(bounds, std::clamp(corr / 4.0, 0.05, 0.5), walkable);
  map.correlation_length_m = corr;

  std::ostringstream desc;
  desc.precision(3);
  if (kind == TrackMapKind::Gp) {
    for (std::size_t k = 0; k < components.size(); ++k) {
      const GpFieldMap& gp = gps[k];
      map.add_layer(components[k], [&gp, &near](const std::vector<Point2>& pts, std::vector<float>& mean, std::vector<float>& sd) {
        const std::vector<GpPrediction> pred = gp.predict_many(pts, true);
        for (std::size_t i = 0; i < pts.size(); ++i) {
          if (!near(pts[i])) continue;  // too far from the database for the map to know the field
          mean[i] = static_cast<float>(pred[i].mean_ut);
          sd[i] = static_cast<float>(gp.reading_sd(pred[i]));
        }
      });
    }
    desc << "Gaussian process (" << gp_kernel_key(gps[0].hyper().kernel) << ", length-scale " << corr << " m)";
  } else {
    // Within-cell sd of a reading, at least the database's median (a cell of one still reading
    // says nothing about where in the cell a device is).
    const double cell = in.walks.empty() ? (site.grid_cell_m > 0 ? site.grid_cell_m : 1.0) : in.cell_m;
    CellTable table;
    table.cell = cell;
    for (const Fingerprint& fp : cells) {
      const Point2 c{site.grid_origin.x, site.grid_origin.y};
      const Point2 p{fp.position.x - (in.walks.empty() ? c.x : 0.0), fp.position.y - (in.walks.empty() ? c.y : 0.0)};
      table.by_cell[{static_cast<long long>(std::floor(p.x / cell)), static_cast<long long>(std::floor(p.y / cell))}] = &fp;
    }
    const Point2 shift = in.walks.empty() ? site.grid_origin : Point2{0, 0};
    for (Component c : components) {
      const auto k = static_cast<std::size_t>(c);
      std::vector<double> sds;
      for (const Fingerprint& fp : cells)
        if (std::isfinite(fp.stddev[k])) sds.push_back(fp.stddev[k]);
      const double floor_sd = std::max(median(sds), 0.05);
      if (kind == TrackMapKind::Cells) {
        map.add_layer(c, [&](const std::vector<Point2>& pts, std::vector<float>& mean, std::vector<float>& sd) {
          for (std::size_t i = 0; i < pts.size(); ++i) {
            const Fingerprint* fp = table.at({pts[i].x - shift.x, pts[i].y - shift.y});
            if (!fp || !std::isfinite(fp->mean[k])) continue;
            mean[i] = static_cast<float>(fp->mean[k]);
            const double s = std::isfinite(fp->stddev[k]) ? std::max(fp->stddev[k], floor_sd) : floor_sd;
            sd[i] = static_cast<float>(s);
          }
        });
      } else {
        // IDW's own error, measured on the database: each cell predicted from the others.
        const IdwInterpolator idw(cells, c, 2.0, 3.0 * cell);
        double se = 0;
        int n = 0;
        for (std::size_t j = 0; j < cells.size(); ++j) {
          if (j % std::max<std::size_t>(1, cells.size() / 200) != 0) continue;  // at most ~200 checks
          std::vector<Fingerprint> others = cells;
          others.erase(others.begin() + static_cast<long>(j));
          const double v = IdwInterpolator(others, c, 2.0, 3.0 * cell).value_at(cells[j].position);
          if (std::isfinite(v) && std::isfinite(cells[j].mean[k])) {
            se += (v - cells[j].mean[k]) * (v - cells[j].mean[k]);
            ++n;
          }
        }
        const double s = std::sqrt(floor_sd * floor_sd + (n > 0 ? se / n : 0.0));
        map.add_layer(c, [&](const std::vector<Point2>& pts, std::vector<float>& mean, std::vector<float>& sd) {
          for (std::size_t i = 0; i < pts.size(); ++i) {
            const double v = idw.value_at(pts[i]);
            if (!std::isfinite(v)) continue;
            mean[i] = static_cast<float>(v);
            sd[i] = static_cast<float>(s);
          }
        });
      }
    }
    desc << (kind == TrackMapKind::Cells ? "cells of " : "inverse-distance interpolation of cells of ") << cell << " m";
  }
  if (map.mapped_cells().empty()) throw std::invalid_argument("the map has no walkable area with a value");
  map.description = desc.str();
  return map;
}

}  // namespace lodestone
