// The accept/withdraw hysteresis and the human-readable reasons a calibration is not (yet)
// acceptable, which the CLI prints and a wizard can show beside its traffic lights.
#include "calibration/acceptance_gate.h"

#include <cstdio>

namespace lodestone {

bool AcceptanceGate::meets_accept(const QualityMetrics& q) const {
  return q.gaps_pct < t_.accept_gaps_pct && q.variance_pct < t_.accept_variance_pct &&
         q.wobble_pct < t_.accept_wobble_pct && q.fit_error_pct < t_.accept_fit_error_pct;
}

bool AcceptanceGate::meets_withdraw(const QualityMetrics& q) const {
  return q.gaps_pct > t_.withdraw_gaps_pct && q.variance_pct > t_.withdraw_variance_pct &&
         q.wobble_pct > t_.withdraw_wobble_pct && q.fit_error_pct > t_.withdraw_fit_error_pct;
}

bool AcceptanceGate::update(const QualityMetrics& q) {
  if (!q.field_ok()) accepted_ = false;
  else if (!accepted_ && meets_accept(q)) accepted_ = true;
  else if (accepted_ && meets_withdraw(q)) accepted_ = false;
  return accepted_;
}

std::vector<std::string> AcceptanceGate::shortfalls(const QualityMetrics& q) const {
  std::vector<std::string> out;
  char buf[160];
  const auto check = [&](const char* name, double v, double limit) {
    if (v < limit) return;
    std::snprintf(buf, sizeof buf, "%s %.2f %% >= %.2f %%", name, v, limit);
    out.emplace_back(buf);
  };
  check("gaps", q.gaps_pct, t_.accept_gaps_pct);
  check("variance", q.variance_pct, t_.accept_variance_pct);
  check("wobble", q.wobble_pct, t_.accept_wobble_pct);
  check("fit error", q.fit_error_pct, t_.accept_fit_error_pct);
  if (q.field_checked && !q.field_in_range) {
    std::snprintf(buf, sizeof buf, "field %.2f uT outside the accepted geomagnetic range", q.field_ut);
    out.emplace_back(buf);
  }
  if (q.field_checked && !q.field_matches_expected && q.field_deviation_pct && q.expected_field_ut) {
    std::snprintf(buf, sizeof buf, "field %.2f uT is %+.1f %% from the expected %.2f uT", q.field_ut,
                  *q.field_deviation_pct, *q.expected_field_ut);
    out.emplace_back(buf);
  }
  return out;
}

}  // namespace lodestone
