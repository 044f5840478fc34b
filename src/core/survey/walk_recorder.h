// Recording a continuous walk: samples stream in while the surveyor marks waypoints as they pass
// them; each waypoint takes the time of the latest sample, so positions between waypoints are
// interpolated in time (Walk::position_at), as in the Indoor Location Competition datasets.
#pragma once

#include <string>

#include "survey/site.h"
#include "survey/walk.h"

namespace lodestone {

class WalkRecorder {
 public:
  void start(std::string name, std::string sensor_id);
  bool recording() const { return recording_; }
  void add_sample(const RawSample& s);  // ignored unless recording; out-of-order times are dropped
  // Marks the surveyor's position now (at the latest sample's time). False, and nothing recorded,
  // before the first sample or when not recording.
  bool add_waypoint(const Point2& p);
  // The walk so far: samples outside the first..last waypoint span stay (they have no position).
  const Walk& walk() const { return walk_; }
  // Ends the recording and returns the walk. A walk with fewer than two waypoints has no ground
  // truth to bin: usable() says whether it is worth storing.
  Walk finish();
  static bool usable(const Walk& w) { return w.waypoints.size() >= 2 && !w.samples.empty(); }
  void cancel();
  // The plan frame changed under a running walk (re-scale, origin, axis): the waypoints clicked so
  // far move with it so they stay on their plan pixels (survey/plan_scale.h reframe_point).
  void reframe(const FloorPlan& from, const FloorPlan& to);

 private:
  Walk walk_;
  bool recording_ = false;
};

}  // namespace lodestone
