// Building a fingerprint database from walks by spatial binning: every sample with a ground-truth
// position falls into a square cell; each cell with enough samples becomes one fingerprint.
#pragma once

#include <vector>

#include "fingerprint/fingerprint.h"
#include "survey/site.h"
#include "survey/walk.h"

namespace lodestone {

struct BinningParams {
  double cell_m = 1.0;        // cell size
  int min_samples = 1;        // cells with fewer samples are dropped
  bool keep_samples = false;  // store the raw samples in each fingerprint (large)
};

// Fingerprints at the centroid of the samples in each cell (not the cell centre, so that a sparse
// walk through the corner of a cell is placed where it was measured). Rooms from the walk's room
// labels (majority) or else the site polygons. Throws std::invalid_argument for cell_m <= 0.
std::vector<Fingerprint> bin_walks(const std::vector<const Walk*>& walks, const Site& site,
                                   const BinningParams& params);

}  // namespace lodestone
