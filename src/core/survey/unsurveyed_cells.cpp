// Finding the unsurveyed grid cells with one pass over the fingerprints.
#include "survey/unsurveyed_cells.h"

#include <cmath>
#include <set>
#include <utility>

namespace lodestone {

std::vector<GridCell> unsurveyed_cells(const SiteData& sd, const Bounds& area) {
  const Site& site = sd.site;
  const double c = site.grid_cell_m;
  std::vector<GridCell> out;
  if (!(c > 0.0) || !area.valid || area.width() <= 0 || area.height() <= 0) return out;
  const double gx = site.grid_origin.x, gy = site.grid_origin.y;
  auto cell_of = [&](double x, double y) {
    return std::pair<long, long>{static_cast<long>(std::floor((x - gx) / c)), static_cast<long>(std::floor((y - gy) / c))};
  };
  std::set<std::pair<long, long>> measured;
  for (const auto& fp : sd.fingerprints) measured.insert(cell_of(fp.position.x, fp.position.y));
  const auto [i0, j0] = cell_of(area.min_x, area.min_y);
  const auto [i1, j1] = cell_of(area.max_x, area.max_y);
  for (long j = j0; j <= j1; ++j)
    for (long i = i0; i <= i1; ++i) {
      const Point2 centre{gx + (i + 0.5) * c, gy + (j + 0.5) * c};
      const bool in_area = site.rooms.empty() ? (centre.x >= area.min_x && centre.x <= area.max_x &&
                                                 centre.y >= area.min_y && centre.y <= area.max_y)
                                              : site.room_at(centre) >= 0;
      if (!in_area) continue;
      if (site.in_obstacle(centre) || !measured.count({i, j})) out.push_back({{gx + i * c, gy + j * c}, c});
    }
  return out;
}

}  // namespace lodestone
