// Survey grid cells: snapping, reachability and lookup of the fingerprint recorded in a cell.
#include "survey/survey_grid.h"

#include <cmath>

namespace lodestone {

CellIndex cell_index_of(const Site& site, const Point2& p) {
  const double c = site.grid_cell_m;
  return {static_cast<long>(std::floor((p.x - site.grid_origin.x) / c)),
          static_cast<long>(std::floor((p.y - site.grid_origin.y) / c))};
}

Point2 cell_centre(const Site& site, const CellIndex& cell) {
  const double c = site.grid_cell_m;
  return {site.grid_origin.x + (static_cast<double>(cell.i) + 0.5) * c,
          site.grid_origin.y + (static_cast<double>(cell.j) + 0.5) * c};
}

Bounds survey_extent(const SiteData& sd) {
  Bounds b;
  for (const Room& r : sd.site.rooms)
    for (const Point2& p : r.outline) b.extend(p);
  if (b.valid) return b;
  const FloorPlan& plan = sd.site.plan;
  if (plan.scaled() && plan.width_px > 0 && plan.height_px > 0) {
    // All four corners: with a rotated axis the plan is not axis-aligned in site metres.
    b.extend(plan.to_site(0.0, 0.0));
    b.extend(plan.to_site(plan.width_px, 0.0));
    b.extend(plan.to_site(0.0, plan.height_px));
    b.extend(plan.to_site(plan.width_px, plan.height_px));
    return b;
  }
  for (const Fingerprint& fp : sd.fingerprints) b.extend(fp.position);
  return b;
}

namespace {
bool reachable_centre(const SiteData& sd, const Bounds& extent, const Point2& centre) {
  const Site& site = sd.site;
  const bool inside = site.rooms.empty() ? (centre.x >= extent.min_x && centre.x <= extent.max_x &&
                                            centre.y >= extent.min_y && centre.y <= extent.max_y)
                                         : site.room_at(centre) >= 0;
  return inside && !site.in_obstacle(centre);
}
}  // namespace

std::vector<CellIndex> reachable_cells(const SiteData& sd) {
  std::vector<CellIndex> out;
  if (!(sd.site.grid_cell_m > 0.0)) return out;
  const Bounds extent = survey_extent(sd);
  if (!extent.valid) return out;
  const CellIndex lo = cell_index_of(sd.site, {extent.min_x, extent.min_y});
  const CellIndex hi = cell_index_of(sd.site, {extent.max_x, extent.max_y});
  for (long j = lo.j; j <= hi.j; ++j)
    for (long i = lo.i; i <= hi.i; ++i)
      if (reachable_centre(sd, extent, cell_centre(sd.site, {i, j}))) out.push_back({i, j});
  return out;
}

bool is_reachable(const SiteData& sd, const CellIndex& cell) {
  if (!(sd.site.grid_cell_m > 0.0)) return false;
  const Bounds extent = survey_extent(sd);
  return extent.valid && reachable_centre(sd, extent, cell_centre(sd.site, cell));
}

int fingerprint_in_cell(const SiteData& sd, const CellIndex& cell) {
  if (!(sd.site.grid_cell_m > 0.0)) return -1;
  for (int k = static_cast<int>(sd.fingerprints.size()) - 1; k >= 0; --k)
    if (cell_index_of(sd.site, sd.fingerprints[static_cast<size_t>(k)].position) == cell) return k;
  return -1;
}

}  // namespace lodestone
