// Accuracy evaluation as in the paper's Tables IX-XI: every fingerprint as a test position against
// the database (leave-one-out or include-self), or every route sample against a database.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "fingerprint/localizer.h"
#include "survey/walk.h"

namespace lodestone {

enum class Protocol { LeaveOneOut, IncludeSelf };
std::string_view protocol_key(Protocol p);  // "loo", "include-self"
std::optional<Protocol> protocol_from_key(std::string_view key);

struct ErrorSummary {
  size_t n = 0;
  double mean_m = 0, median_m = 0, p90_m = 0, min_m = 0, max_m = 0;
  double within_1m_pct = 0;
  std::optional<double> room_pct;  // unset when rooms are unknown
};

// Sorted errors (the empirical CDF) with their summary.
struct EvaluationResult {
  LocalizerParams params;
  Protocol protocol = Protocol::LeaveOneOut;
  bool room_known = false;
  ErrorSummary summary;
  std::vector<double> errors_m;           // per test point, in test order
  std::vector<Point2> truth, estimates;   // per test point
  std::vector<char> room_correct;         // per test point (when rooms known)
  std::vector<double> sorted_errors() const;
};

ErrorSummary summarize_errors(const std::vector<double>& errors, const std::vector<char>* room_correct);

// Tables IX (room_known false) and X (true). Throws std::invalid_argument on an empty database or
// leave-one-out on a single fingerprint.
EvaluationResult evaluate_fingerprints(const FingerprintDb& db, const LocalizerParams& params,
                                       Protocol protocol, bool room_known);

struct RouteOptions {
  double every_s = 0.0;       // 0: every sample with ground truth; else one query per interval
  bool room_known = false;    // restrict to the true room (needs site rooms)
};

// Table XI: each selected sample of the walk located against the database; ground truth from
// the walk's poses or waypoints. site gives the rooms of the true positions.
EvaluationResult evaluate_route(const FingerprintDb& db, const LocalizerParams& params, const Walk& walk,
                                const Site& site, const RouteOptions& options);

}  // namespace lodestone
