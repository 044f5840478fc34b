// Tracking a recorded walk from its first reading to its last, with the paper-style evaluation:
// the error of the estimate against the walk's ground truth every `every_s` seconds, the same for
// dead reckoning alone from the same start, and when the filter converged.
#pragma once

#include <optional>
#include <vector>

#include "fingerprint/evaluation.h"
#include "motion/odometry.h"
#include "tracking/particle_filter.h"
#include "tracking/tracking_map.h"
#include "survey/walk.h"

namespace lodestone {

struct TrackOptions {
  TrackerParams filter;
  bool global = false;          // unknown start: particles over the whole walkable area
  double every_s = 1.0;         // evaluation epochs
  double start_pos_sd_m = 0.1;  // known start
  double start_heading_sd_rad = 0.05;
  double align_distance_m = 1.0;  // travel over which the start heading is read off the ground truth
};

struct TrackEpoch {
  double t = 0.0;
  TrackEstimate estimate;
  std::optional<Point2> truth;
  double error_m = 0.0;            // NaN without truth
  Point2 dead_reckoning;           // odometry alone from the same start
  double dead_reckoning_error_m = 0.0;
};

struct TrackResult {
  std::vector<TrackEpoch> epochs;
  ErrorSummary summary;              // over the epochs with truth
  ErrorSummary dead_reckoning;       // the same epochs
  std::optional<double> converged_s; // from the first reading until the error stays < 1 m with spread < 1 m
  int lost_events = 0;
  int particles = 0;
  long long filter_updates = 0;      // readings the filter was weighed by
  double update_distance_m = 0.0;
  Pose2 start;                       // the known start (or the truth start, for dead reckoning, with --global)
};

// The start pose from ground truth: the first reading's position, and the heading that turns the
// odometry's first `align_distance_m` of travel onto the truth's. nullopt without ground truth at
// the first reading or without that much travel.
std::optional<Pose2> start_pose_from_truth(const Walk& walk, const std::vector<Pose2>& odometry_track,
                                           double align_distance_m);

// Tracks `walk` with `odo` (one step per sample) on `map`, reading the map's components from each
// sample. Throws std::invalid_argument when the odometry does not match the walk, when a known
// start is asked for but the walk has no ground truth at its start, or when the start is outside
// the map's walkable area.
TrackResult track_walk(const Walk& walk, const Odometry& odo, const TrackingMap& map, const TrackOptions& opt);

}  // namespace lodestone
