// Per-cell pairing of two surveys and the raster of their difference.
#include "field/difference_map.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <utility>

namespace lodestone {

namespace {

using CellKey = std::pair<long, long>;  // (row j, column i): std::map orders them row-major

struct CellMean {
  double sum = 0.0;
  int n = 0;
};

std::map<CellKey, CellMean> cell_means(const std::vector<Fingerprint>& fps, const Site& site, Component c) {
  const double size = site.grid_cell_m;
  std::map<CellKey, CellMean> out;
  for (const auto& fp : fps) {
    const double v = value(fp.mean, c);
    if (!std::isfinite(v)) continue;
    const long i = static_cast<long>(std::floor((fp.position.x - site.grid_origin.x) / size));
    const long j = static_cast<long>(std::floor((fp.position.y - site.grid_origin.y) / size));
    CellMean& m = out[{j, i}];
    m.sum += v;
    ++m.n;
  }
  return out;
}

}  // namespace

DifferenceMap difference_map(const std::vector<Fingerprint>& before, const std::vector<Fingerprint>& after,
                             const Site& site, Component c, double threshold_ut) {
  if (!(site.grid_cell_m > 0.0)) throw std::invalid_argument("the site grid cell size must be positive");
  if (!std::isfinite(threshold_ut) || threshold_ut < 0.0)
    throw std::invalid_argument("the change threshold must be a non-negative number of uT");
  const auto a = cell_means(before, site, c);
  const auto b = cell_means(after, site, c);
  DifferenceMap d;
  const double size = site.grid_cell_m;
  for (const auto& [key, m] : a) {
    const auto it = b.find(key);
    if (it == b.end()) {
      ++d.only_before;
      continue;
    }
    CellChange cc;
    cc.centre = {site.grid_origin.x + (key.second + 0.5) * size, site.grid_origin.y + (key.first + 0.5) * size};
    cc.before = m.sum / m.n;
    cc.after = it->second.sum / it->second.n;
    cc.delta = cc.after - cc.before;
    cc.changed = std::abs(cc.delta) > threshold_ut;
    d.changed_count += cc.changed ? 1 : 0;
    d.max_abs_delta = std::max(d.max_abs_delta, std::abs(cc.delta));
    d.cells.push_back(cc);
  }
  for (const auto& [key, m] : b)
    if (!a.count(key)) ++d.only_after;
  return d;
}

Raster difference_raster(const DifferenceMap& diff, const Site& site, const RasterParams& params) {
  // The deltas as fingerprints at the cell centres: cell_raster then fills each cell exactly.
  std::vector<Fingerprint> cells;
  cells.reserve(diff.cells.size());
  for (const auto& cc : diff.cells) {
    Fingerprint fp;
    fp.position = cc.centre;
    fp.mean.fill(std::nan(""));
    fp.mean[static_cast<int>(Component::F)] = cc.delta;
    cells.push_back(std::move(fp));
  }
  return cell_raster(cells, site, Component::F, params);
}

}  // namespace lodestone
