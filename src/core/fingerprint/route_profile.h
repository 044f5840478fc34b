// The field along a route against the fingerprint map at the same positions (the paper's
// Figure 15) and their Pearson correlation (the paper reports 0.93 averaged over X, Y and Z).
// "The same position" is the fingerprint nearest to the route point's ground truth, kept only when
// it lies within max_distance_m (a route point far from every fingerprint has no counterpart).
#pragma once

#include <array>
#include <optional>
#include <vector>

#include "fingerprint/fingerprint_db.h"
#include "survey/walk.h"

namespace lodestone {

// Pearson's r of two equally long series; nullopt for fewer than 3 pairs or a constant series.
std::optional<double> pearson_correlation(const std::vector<double>& a, const std::vector<double>& b);

struct RouteProfileOptions {
  double max_distance_m = 1.0;  // nearest fingerprint farther than this: point dropped
  double every_s = 0.0;         // 0: every sample with ground truth
};

// One route point matched to its fingerprint.
struct RoutePoint {
  double t_s = 0.0;
  double along_m = 0.0;          // distance travelled along the true route from its start
  Point2 truth;
  size_t fingerprint = 0;        // index into the database
  ComponentValues route{};       // the walk's reading (NaN where unavailable)
  ComponentValues map{};         // that fingerprint's mean
};

struct RouteProfile {
  std::vector<RoutePoint> points;
  std::array<std::optional<double>, kComponentCount> correlation;  // per component
  std::optional<double> mean_xyz_correlation;  // mean of X', Y', Z' (the paper's 0.93)
  size_t skipped_far = 0;        // route points without a fingerprint within max_distance_m

  // The series of one component (NaN pairs dropped) for a chart: along_m, route, fingerprint.
  void series(Component c, std::vector<double>& along, std::vector<double>& route,
              std::vector<double>& fingerprint) const;
};

RouteProfile route_profile(const FingerprintDb& db, const Walk& walk, const RouteProfileOptions& options);

}  // namespace lodestone
