// MotionCal's acceptance rule with hysteresis as a small stateful object: a calibration becomes
// acceptable when all four metrics are good and is withdrawn only when all four are clearly bad.
#pragma once

#include <string>
#include <vector>

#include "calibration/quality_metrics.h"
#include "text/message.h"

namespace lodestone {

struct AcceptanceThresholds {
  // MotionCal gui.cpp via notes A3: accept when gaps < 15, variance < 4.5, wobble < 4, fit error < 5 (%).
  double accept_gaps_pct = 15.0;
  double accept_variance_pct = 4.5;
  double accept_wobble_pct = 4.0;
  double accept_fit_error_pct = 5.0;
  // ... and withdraw only when gaps > 20, variance > 5, wobble > 5 and fit error > 6 all hold.
  double withdraw_gaps_pct = 20.0;
  double withdraw_variance_pct = 5.0;
  double withdraw_wobble_pct = 5.0;
  double withdraw_fit_error_pct = 6.0;
};

// Feed it the metrics of each new fit (a live wizard refits as samples arrive). The hysteresis
// keeps the "accept" button from flickering while the user is still rotating. A field outside
// 22-67 uT (or far from the expected one) is never acceptable and withdraws at once: such a
// solution is wrong whatever its coverage (MotionCal discards it before the metrics, notes A3).
class AcceptanceGate {
 public:
  explicit AcceptanceGate(AcceptanceThresholds thresholds = {}) : t_(thresholds) {}
  bool update(const QualityMetrics& q);
  bool accepted() const { return accepted_; }
  void reset() { accepted_ = false; }
  const AcceptanceThresholds& thresholds() const { return t_; }

  bool meets_accept(const QualityMetrics& q) const;
  bool meets_withdraw(const QualityMetrics& q) const;
  // Human-readable reasons why `q` does not meet the accept rule ("gaps 48.2 % >= 15 %"); empty when it does.
  std::vector<std::string> shortfalls(const QualityMetrics& q) const;
  // The same as keyed messages, for the GUI to translate.
  std::vector<Message> shortfall_messages(const QualityMetrics& q) const;

 private:
  AcceptanceThresholds t_;
  bool accepted_ = false;
};

}  // namespace lodestone
