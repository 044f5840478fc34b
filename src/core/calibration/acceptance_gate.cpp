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

std::vector<Message> AcceptanceGate::shortfall_messages(const QualityMetrics& q) const {
  std::vector<Message> out;
  const auto check = [&](const char* key, double v, double limit) {
    if (v >= limit) out.push_back(Message(key).arg(v, 2).arg(limit, 2));
  };
  check(LODESTONE_TR_NOOP("lodestone::core", "gaps %1 % >= %2 %"), q.gaps_pct, t_.accept_gaps_pct);
  check(LODESTONE_TR_NOOP("lodestone::core", "variance %1 % >= %2 %"), q.variance_pct, t_.accept_variance_pct);
  check(LODESTONE_TR_NOOP("lodestone::core", "wobble %1 % >= %2 %"), q.wobble_pct, t_.accept_wobble_pct);
  check(LODESTONE_TR_NOOP("lodestone::core", "fit error %1 % >= %2 %"), q.fit_error_pct, t_.accept_fit_error_pct);
  if (q.field_checked && !q.field_in_range)
    out.push_back(Message(LODESTONE_TR_NOOP("lodestone::core", "field %1 uT outside the accepted geomagnetic range"))
                      .arg(q.field_ut, 2));
  if (q.field_checked && !q.field_matches_expected && q.field_deviation_pct && q.expected_field_ut)
    out.push_back(Message(LODESTONE_TR_NOOP("lodestone::core", "field %1 uT is %2 % from the expected %3 uT"))
                      .arg(q.field_ut, 2)
                      .arg(*q.field_deviation_pct, 1, true)
                      .arg(*q.expected_field_ut, 2));
  return out;
}

std::vector<std::string> AcceptanceGate::shortfalls(const QualityMetrics& q) const {
  std::vector<std::string> out;
  for (const Message& m : shortfall_messages(q)) out.push_back(m.text());
  return out;
}

}  // namespace lodestone
