// Per-component mean, standard deviation and range over a site's fingerprints (Tables VII-VIII).
#include "fingerprint/field_statistics.h"

#include <algorithm>
#include <cmath>

namespace lodestone {

std::array<ComponentStats, kComponentCount> field_statistics(const std::vector<Fingerprint>& fps) {
  std::array<ComponentStats, kComponentCount> out{};
  for (int k = 0; k < kComponentCount; ++k) {
    ComponentStats& s = out[k];
    double sum = 0;
    for (const auto& fp : fps) {
      const double v = fp.mean[k];
      if (!std::isfinite(v)) continue;
      if (s.n == 0) s.min = s.max = v;
      s.min = std::min(s.min, v);
      s.max = std::max(s.max, v);
      sum += v;
      ++s.n;
    }
    if (s.n == 0) continue;
    s.mean = sum / s.n;
    double ss = 0;
    for (const auto& fp : fps)
      if (std::isfinite(fp.mean[k])) ss += (fp.mean[k] - s.mean) * (fp.mean[k] - s.mean);
    // Sample standard deviation, as a spreadsheet would report it for Table VII.
    s.stddev = s.n > 1 ? std::sqrt(ss / (s.n - 1)) : 0.0;
  }
  return out;
}

}  // namespace lodestone
