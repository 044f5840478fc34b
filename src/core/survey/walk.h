// A walk: a timestamped sample stream with ground truth, either as waypoints (positions
// interpolated linearly in time, as in the Indoor Location Competition data) or a pose per sample.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "field/raw_sample.h"
#include "survey/geometry.h"

namespace lodestone {

struct Waypoint {
  double t = 0.0;
  Point2 position;
};

struct Walk {
  std::int64_t id = 0;
  std::string name;
  std::string sensor_id;
  std::vector<RawSample> samples;           // sorted by t
  std::vector<Waypoint> waypoints;          // sorted by t; may be empty when poses are given
  std::vector<Point2> poses;                // empty, or one per sample
  std::vector<std::string> rooms;           // empty, or one per sample (from the source file)

  // Ground-truth position of sample i: its pose, else the waypoints interpolated at its time
  // (nullopt outside the first..last waypoint span or with no ground truth at all).
  std::optional<Point2> position_of_sample(size_t i) const;
  std::optional<Point2> position_at(double t) const;
  double duration() const;
};

}  // namespace lodestone
