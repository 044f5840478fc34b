// The odometry of a recorded walk as the motion verbs (ratslam, track) choose it: measured v, w
// columns when the walk CSV has them, pedestrian dead reckoning on its IMU, or odometry simulated
// from its ground truth (truth-noise), which trims the walk to the span that has ground truth.
#pragma once

#include <optional>
#include <string>

#include "motion/odometry.h"
#include "survey/walk.h"

namespace lodestone::cli {

// Keeps the samples inside the span with ground truth (a competition walk records before its first
// and after its last waypoint); returns how many were dropped. std::invalid_argument without ground
// truth or with a gap inside the span.
std::size_t trim_to_truth(Walk& w);

// Whether the CSV at `path` has the columns `v` and `w`.
bool has_velocity_columns(const std::string& path);

// The default source for a walk read from `path`: columns when it is a CSV with v, w; else
// `fallback`.
OdometrySource default_odometry_source(const std::string& path, OdometrySource fallback);

// The odometry of `walk` (read from `path`) from `source`; truth-noise trims `walk` first and says
// so in the note. UsageError-worthy problems (columns from a file that is not a CSV) throw
// std::invalid_argument with the reason.
Odometry walk_odometry(const std::string& path, Walk& walk, OdometrySource source, const OdometryParams& params);

}  // namespace lodestone::cli
