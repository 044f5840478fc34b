// Route estimation as the paper's Table XI (Sec. IV-A): every route point of a walk located with
// Algorithm 1 against a site's database, globally and with the room known, for one, two and three
// components (F, H/Z, X'Y'Z'). A set that cannot be computed (no gravity for H/Z, no rooms) keeps
// the reason instead of a result, so one missing sensor never hides the other columns.
#pragma once

#include <array>
#include <optional>
#include <string>

#include "fingerprint/evaluation.h"

namespace lodestone {

inline constexpr std::array<ComponentSet, 3> kAllComponentSets{ComponentSet::F, ComponentSet::HZ, ComponentSet::XYZ};

struct RouteTableOptions {
  double sigma_ut = 2.0;                                 // paper, Sec. III-A
  EstimateMethod method = EstimateMethod::WeightedMean;  // paper, equation (8)
  double every_s = 0.0;                                  // 0: every sample with ground truth
};

// One column of Table XI: a result or why there is none.
struct RouteColumn {
  std::optional<EvaluationResult> result;
  std::string error;
};

struct RouteTable {
  std::string walk_name;
  RouteTableOptions options;
  std::array<RouteColumn, 3> global;      // F, HZ, XYZ
  std::array<RouteColumn, 3> room_known;  // F, HZ, XYZ; errors when the database has no rooms
  bool rooms_available = false;
};

int component_set_index(ComponentSet s);  // F 0, HZ 1, XYZ 2

// Throws std::invalid_argument only for an empty database; per-column failures are recorded.
RouteTable evaluate_route_table(const FingerprintDb& db, const Walk& walk, const Site& site,
                                const RouteTableOptions& options);

}  // namespace lodestone
