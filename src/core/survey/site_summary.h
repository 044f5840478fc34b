// How much of a site was surveyed: fingerprints, grid cells holding one, and areas in m^2, for the
// site statistics page beside the paper's Tables VII-VIII (which quote each site's area).
#pragma once

#include "survey/project.h"

namespace lodestone {

struct SiteSummary {
  int fingerprints = 0;
  int surveyed_cells = 0;         // distinct grid cells with at least one fingerprint
  double surveyed_area_m2 = 0.0;  // surveyed_cells * cell^2
  double room_area_m2 = 0.0;      // sum of the room polygons
  double obstacle_area_m2 = 0.0;  // sum of the obstacle polygons
  double cell_m = 0.0;
};

SiteSummary summarize_site(const SiteData& sd);

}  // namespace lodestone
