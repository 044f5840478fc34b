// Whether two sites are surveys of the same floor: the overlap of their footprints in the site
// frame. A difference map between two sites is only meaningful for a re-survey (or an earlier
// survey) of the same place; the house against the street gave a plausible "50 of 75 cells
// changed" because both frames start at (0, 0).
#pragma once

#include "survey/project.h"

namespace lodestone {

// Intersection over union of the two footprints (0 .. 1): a site's rooms when it has any, else
// the grid cells (site.grid_cell_m, at least 0.25 m) that hold a fingerprint. 0 when either
// footprint is empty.
double site_overlap(const SiteData& a, const SiteData& b);

// The share of overlap from which two sites count as surveys of the same floor.
inline constexpr double kSameFloorOverlap = 0.5;

}  // namespace lodestone
