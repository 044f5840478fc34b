// Averaging raw samples into a fingerprint's mean and standard deviation per component.
#include "fingerprint/fingerprint.h"

#include <cmath>
#include <limits>

namespace lodestone {

void summarize_samples(Fingerprint& fp) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  fp.sample_count = static_cast<int>(fp.samples.size());
  fp.mean.fill(nan);
  fp.stddev.fill(nan);
  if (fp.samples.empty()) return;
  ComponentValues sum{}, sum_sq{};
  sum.fill(0.0);
  sum_sq.fill(0.0);
  for (const auto& s : fp.samples) {
    const ComponentValues c = s.components();
    for (int k = 0; k < kComponentCount; ++k) {
      sum[k] += c[k];
      sum_sq[k] += c[k] * c[k];
    }
  }
  const double n = static_cast<double>(fp.samples.size());
  for (int k = 0; k < kComponentCount; ++k) {
    if (!std::isfinite(sum[k])) continue;
    const double m = sum[k] / n;
    fp.mean[k] = m;
    fp.stddev[k] = std::sqrt(std::max(0.0, sum_sq[k] / n - m * m));
  }
}

}  // namespace lodestone
