// A field map sampled on grid points, for export: per point its position and, for each mapped
// component, the predicted mean and the sd of that prediction (uT). Plain data: the GP maps fill
// it (gpmap/gp_grid.h), the exporters write it (io/db_export.h).
#pragma once

#include <vector>

#include "field/field_components.h"
#include "survey/geometry.h"

namespace lodestone {

struct FieldGridLayer {
  Component component = Component::F;
  std::vector<double> mean_ut;   // one per point
  std::vector<double> sd_ut;
};

struct FieldGrid {
  double spacing_m = 0.0;
  std::vector<Point2> points;    // site metres
  std::vector<FieldGridLayer> layers;
};

}  // namespace lodestone
