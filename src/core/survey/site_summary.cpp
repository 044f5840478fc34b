// Counting surveyed cells on the site grid and summing polygon areas.
#include "survey/site_summary.h"

#include <cmath>
#include <set>
#include <utility>

namespace lodestone {

SiteSummary summarize_site(const SiteData& sd) {
  SiteSummary s;
  const Site& site = sd.site;
  s.cell_m = site.grid_cell_m;
  s.fingerprints = static_cast<int>(sd.fingerprints.size());
  if (site.grid_cell_m > 0.0) {
    std::set<std::pair<long, long>> cells;
    for (const auto& fp : sd.fingerprints)
      cells.insert({static_cast<long>(std::floor((fp.position.x - site.grid_origin.x) / site.grid_cell_m)),
                    static_cast<long>(std::floor((fp.position.y - site.grid_origin.y) / site.grid_cell_m))});
    s.surveyed_cells = static_cast<int>(cells.size());
    s.surveyed_area_m2 = s.surveyed_cells * site.grid_cell_m * site.grid_cell_m;
  }
  for (const auto& room : site.rooms) s.room_area_m2 += polygon_area(room.outline);
  for (const auto& o : site.obstacles) s.obstacle_area_m2 += polygon_area(o);
  return s;
}

}  // namespace lodestone
