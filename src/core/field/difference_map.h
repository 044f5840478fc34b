// Difference between two surveys of the same site (the paper's moved speaker, Figures 9-10): the
// fingerprints of both are paired by grid cell and the change of one component is taken per cell;
// cells whose change exceeds a threshold are the ones a surveyor must look at (or re-survey).
#pragma once

#include <vector>

#include "field/field_raster.h"

namespace lodestone {

struct CellChange {
  Point2 centre;           // centre of the grid cell, site metres
  double before = 0.0;     // uT
  double after = 0.0;
  double delta = 0.0;      // after - before
  bool changed = false;    // |delta| > threshold
};

struct DifferenceMap {
  std::vector<CellChange> cells;  // cells measured in both surveys, in row-major grid order
  int changed_count = 0;
  int only_before = 0;            // cells measured in one survey only (not compared)
  int only_after = 0;
  double max_abs_delta = 0.0;
};

// Pairs by the grid of `site` (grid_cell_m from grid_origin); when a survey has several
// fingerprints in one cell their mean is used. NaN component values are skipped.
DifferenceMap difference_map(const std::vector<Fingerprint>& before, const std::vector<Fingerprint>& after,
                             const Site& site, Component c, double threshold_ut);

// A cell raster of the deltas (uT, NaN where not compared), on the same pixel grid cell_raster
// would use for `site` and both surveys' fingerprints.
Raster difference_raster(const DifferenceMap& diff, const Site& site, const RasterParams& params);

}  // namespace lodestone
