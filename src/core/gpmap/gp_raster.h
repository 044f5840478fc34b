// A GP map as a heatmap raster: its predicted mean, or its sd (how well the map knows the field
// there), on the same pixel grid as the cell and IDW maps, masked to the walkable area: the rooms
// minus the obstacles, or, on a site without rooms, within the IDW radius of a fingerprint.
#pragma once

#include "field/field_raster.h"
#include "gpmap/gp_map.h"

namespace lodestone {

enum class GpRasterValue { Mean, Sd };

// The walkable area a GP map of a site is drawn on (the rasters here, the grids of gp_site_map.h):
// outside every obstacle and inside a room, or, on a site without rooms (or with mask_to_rooms
// off), within idw_radius_m of a fingerprint with component c, where the IDW heatmap draws. Keeps
// a reference to site: it must outlive the area.
class GpMapArea {
 public:
  GpMapArea(const Site& site, const std::vector<Fingerprint>& fps, Component c, const RasterParams& params);
  bool contains(const Point2& p) const;

 private:
  const Site& site_;
  RasterParams params_;
  bool by_radius_;
  IdwInterpolator near_;
};

Raster gp_raster(const GpFieldMap& map, const std::vector<Fingerprint>& fps, const Site& site, GpRasterValue what,
                 const RasterParams& params);

}  // namespace lodestone
