// Field statistics of a site, as in the paper's Tables VII-VIII: standard deviation (and mean,
// range) of each component over all fingerprints.
#pragma once

#include <vector>

#include "fingerprint/fingerprint.h"

namespace lodestone {

struct ComponentStats {
  int n = 0;        // fingerprints with a finite value
  double mean = 0, stddev = 0, min = 0, max = 0;
};

std::array<ComponentStats, kComponentCount> field_statistics(const std::vector<Fingerprint>& fps);

}  // namespace lodestone
