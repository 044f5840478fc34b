// A site's GP maps on a regular grid over its walkable area, for export (`export --grid gp`).
#pragma once

#include "field/field_grid.h"
#include "survey/project.h"

namespace lodestone {

// Points every spacing metres (walkable_points of the site, or of its walks' positions), with the
// GP map's mean and sd of F, and of the tilt-compensated Z (V) and H when the site's readings have
// them (at least 3). Each component's hyper-parameters are fitted. Throws GpError when F has no
// map, std::invalid_argument for a spacing that is not positive or a grid too large.
FieldGrid gp_field_grid(const SiteData& sd, double spacing_m);

}  // namespace lodestone
