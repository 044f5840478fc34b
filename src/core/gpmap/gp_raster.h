// A GP map as a heatmap raster: its predicted mean, or its sd (how well the map knows the field
// there), on the same pixel grid as the cell and IDW maps, masked to the walkable area: the rooms
// minus the obstacles, or, on a site without rooms, within the IDW radius of a fingerprint.
#pragma once

#include "field/field_raster.h"
#include "gpmap/gp_map.h"

namespace lodestone {

enum class GpRasterValue { Mean, Sd };

Raster gp_raster(const GpFieldMap& map, const std::vector<Fingerprint>& fps, const Site& site, GpRasterValue what,
                 const RasterParams& params);

}  // namespace lodestone
