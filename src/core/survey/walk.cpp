// Ground-truth interpolation for walks.
#include "survey/walk.h"

#include <algorithm>

namespace lodestone {

std::optional<Point2> Walk::position_at(double t) const {
  if (waypoints.empty()) return std::nullopt;
  if (t < waypoints.front().t || t > waypoints.back().t) return std::nullopt;
  auto it = std::lower_bound(waypoints.begin(), waypoints.end(), t,
                             [](const Waypoint& w, double tt) { return w.t < tt; });
  if (it == waypoints.begin()) return it->position;
  const Waypoint& b = *it;
  const Waypoint& a = *(it - 1);
  const double span = b.t - a.t;
  const double f = span > 0 ? (t - a.t) / span : 0.0;
  return Point2{a.position.x + f * (b.position.x - a.position.x),
                a.position.y + f * (b.position.y - a.position.y)};
}

std::optional<Point2> Walk::position_of_sample(size_t i) const {
  if (i >= samples.size()) return std::nullopt;
  if (poses.size() == samples.size()) return poses[i];
  return position_at(samples[i].t);
}

double Walk::duration() const {
  if (samples.size() < 2) return 0.0;
  return samples.back().t - samples.front().t;
}

}  // namespace lodestone
