// WalkRecorder: sample and waypoint accumulation for the Survey page's walk mode.
#include "survey/walk_recorder.h"

#include <utility>

#include "survey/plan_scale.h"

namespace lodestone {

void WalkRecorder::reframe(const FloorPlan& from, const FloorPlan& to) {
  for (Waypoint& w : walk_.waypoints) w.position = reframe_point(from, to, w.position);
  for (Point2& p : walk_.poses) p = reframe_point(from, to, p);
}

void WalkRecorder::start(std::string name, std::string sensor_id) {
  walk_ = Walk{};
  walk_.name = std::move(name);
  walk_.sensor_id = std::move(sensor_id);
  recording_ = true;
}

void WalkRecorder::add_sample(const RawSample& s) {
  if (!recording_) return;
  if (!walk_.samples.empty() && s.t < walk_.samples.back().t) return;  // Walk requires sorted times
  walk_.samples.push_back(s);
}

bool WalkRecorder::add_waypoint(const Point2& p) {
  if (!recording_ || walk_.samples.empty()) return false;
  const double t = walk_.samples.back().t;
  if (!walk_.waypoints.empty() && walk_.waypoints.back().t == t) {
    walk_.waypoints.back().position = p;  // two clicks within one sample period: the later wins
    return true;
  }
  walk_.waypoints.push_back({t, p});
  return true;
}

Walk WalkRecorder::finish() {
  recording_ = false;
  Walk w = std::move(walk_);
  walk_ = Walk{};
  return w;
}

void WalkRecorder::cancel() {
  recording_ = false;
  walk_ = Walk{};
}

}  // namespace lodestone
