#include "gpmap/gp_grid.h"

#include "gpmap/gp_site_map.h"

namespace lodestone {

FieldGrid gp_field_grid(const SiteData& sd, double spacing_m) {
  FieldGrid grid;
  grid.spacing_m = spacing_m;
  grid.points = site_walkable_points(sd, spacing_m);
  for (Component c : {Component::F, Component::V, Component::H}) {
    // F always has a map (or the export fails with the reason); Z and H only where the readings
    // had gravity to compensate the tilt with.
    if (c != Component::F && gp_input_for_site(sd, c).obs.size() < 3) continue;
    const SiteGpMap m = build_site_gp_map(sd, c);
    FieldGridLayer layer;
    layer.component = c;
    for (const GpPrediction& p : m.map.predict_many(grid.points, true)) {
      layer.mean_ut.push_back(p.mean_ut);
      layer.sd_ut.push_back(p.sd_ut);
    }
    grid.layers.push_back(std::move(layer));
  }
  return grid;
}

}  // namespace lodestone
