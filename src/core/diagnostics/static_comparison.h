// Compares two static tests (two runs, or two sensors at one spot) as the paper's Table V does:
// per component the means and standard deviations of both, and the "differences in %" printed there,
// which are ratios first / second x 100 (X': 14.33 / 14.48 -> 98.96 %; 100 % means equal).
#pragma once

#include <array>
#include <vector>

#include "diagnostics/static_test.h"

namespace lodestone::diagnostics {

struct ComponentComparison {
  Component component = Component::F;
  double mean_a_ut = 0.0, sd_a_ut = 0.0;  // run A (the first, the reference)
  double mean_b_ut = 0.0, sd_b_ut = 0.0;  // run B (the second)
  double mean_ratio_pct = 0.0;  // Table V "delta mu": mean_a / mean_b x 100; NaN when mean_b is 0
  double sd_ratio_pct = 0.0;    // Table V "delta sigma": sd_a / sd_b x 100; NaN when sd_b is 0
  double mean_diff_ut = 0.0;    // mean_b - mean_a, the shift in microtesla
  // The shift in standard errors, sqrt(sd_a^2/n_a + sd_b^2/n_b): |z| above ~3 is more than noise.
  double z = 0.0;
};

struct StaticComparison {
  std::vector<ComponentComparison> rows;  // components both runs have, in Component order
  const ComponentComparison* find(Component c) const;
};

StaticComparison compare_static_tests(const StaticTestResult& a, const StaticTestResult& b);

}  // namespace lodestone::diagnostics
