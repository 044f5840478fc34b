// Table V's comparison of two static tests.
#include "diagnostics/static_comparison.h"

#include <cmath>
#include <limits>

namespace lodestone::diagnostics {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
double ratio_pct(double a, double b) { return b != 0.0 && std::isfinite(a) && std::isfinite(b) ? a / b * 100.0 : kNaN; }
}  // namespace

const ComponentComparison* StaticComparison::find(Component c) const {
  for (const auto& r : rows)
    if (r.component == c) return &r;
  return nullptr;
}

StaticComparison compare_static_tests(const StaticTestResult& a, const StaticTestResult& b) {
  StaticComparison out;
  for (int i = 0; i < kComponentCount; ++i) {
    const auto c = static_cast<Component>(i);
    const ComponentSummary& sa = a[c];
    const ComponentSummary& sb = b[c];
    if (!sa.valid() || !sb.valid()) continue;
    ComponentComparison r;
    r.component = c;
    r.mean_a_ut = sa.mean_ut;
    r.sd_a_ut = sa.sd_ut;
    r.mean_b_ut = sb.mean_ut;
    r.sd_b_ut = sb.sd_ut;
    r.mean_ratio_pct = ratio_pct(sa.mean_ut, sb.mean_ut);
    r.sd_ratio_pct = ratio_pct(sa.sd_ut, sb.sd_ut);
    r.mean_diff_ut = sb.mean_ut - sa.mean_ut;
    const double se = std::sqrt(sa.sd_ut * sa.sd_ut / static_cast<double>(sa.n) +
                                sb.sd_ut * sb.sd_ut / static_cast<double>(sb.n));
    r.z = std::isfinite(se) && se > 0.0 ? r.mean_diff_ut / se : kNaN;
    out.rows.push_back(r);
  }
  return out;
}

}  // namespace lodestone::diagnostics
