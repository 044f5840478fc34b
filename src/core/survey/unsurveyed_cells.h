// The grid cells of a site that have no fingerprint or lie in an obstacle: what the paper's
// Figure 7 slashes. Shared by the GUI's floor plan and the CLI's heatmap images.
#pragma once

#include <vector>

#include "survey/geometry.h"
#include "survey/project.h"

namespace lodestone {

struct GridCell {
  Point2 corner;  // lower-left, site metres
  double size = 0.0;
};

// Cells of the site grid (site.grid_cell_m from site.grid_origin) whose centres lie in a room (or,
// for a site without rooms, inside area) and that hold no fingerprint or lie in an obstacle.
std::vector<GridCell> unsurveyed_cells(const SiteData& sd, const Bounds& area);

}  // namespace lodestone
