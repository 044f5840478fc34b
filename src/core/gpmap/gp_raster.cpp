#include "gpmap/gp_raster.h"

#include <cmath>

namespace lodestone {

GpMapArea::GpMapArea(const Site& site, const std::vector<Fingerprint>& fps, Component c, const RasterParams& params)
    : site_(site),
      params_(params),
      // Without rooms the surveyed area is where IDW would draw: within its radius of a fingerprint.
      by_radius_(site.rooms.empty() || !params.mask_to_rooms),
      near_(fps, c, params.idw_power, params.idw_radius_m) {}

bool GpMapArea::contains(const Point2& p) const {
  if (masked_out(site_, params_, p)) return false;
  return !by_radius_ || std::isfinite(near_.value_at(p));
}

Raster gp_raster(const GpFieldMap& map, const std::vector<Fingerprint>& fps, const Site& site, GpRasterValue what,
                 const RasterParams& params) {
  Raster r = empty_raster(fps, site, params);
  const GpMapArea area(site, fps, map.component(), params);
  std::vector<Point2> pts;
  std::vector<size_t> index;
  for (int row = 0; row < r.height; ++row)
    for (int col = 0; col < r.width; ++col) {
      const Point2 c = r.centre(col, row);
      if (!area.contains(c)) continue;
      pts.push_back(c);
      index.push_back(static_cast<size_t>(row) * r.width + col);
    }
  const auto pred = map.predict_many(pts, what == GpRasterValue::Sd);
  for (size_t i = 0; i < pts.size(); ++i)
    r.values[index[i]] = static_cast<float>(what == GpRasterValue::Mean ? pred[i].mean_ut : pred[i].sd_ut);
  return r;
}

}  // namespace lodestone
