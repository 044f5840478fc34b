// Running the particle filter over a recorded walk and scoring it against the ground truth.
#include "tracking/track_run.h"

#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

namespace lodestone {

std::optional<Pose2> start_pose_from_truth(const Walk& walk, const std::vector<Pose2>& track, double align_distance_m) {
  if (walk.samples.empty() || track.size() != walk.samples.size()) return std::nullopt;
  const std::optional<Point2> p0 = walk.position_of_sample(0);
  if (!p0) return std::nullopt;
  for (std::size_t i = 1; i < track.size(); ++i) {
    const double ox = track[i].x - track[0].x, oy = track[i].y - track[0].y;
    if (std::hypot(ox, oy) < align_distance_m) continue;
    const std::optional<Point2> pi = walk.position_of_sample(i);
    if (!pi) return std::nullopt;
    const double tx = pi->x - p0->x, ty = pi->y - p0->y;
    if (std::hypot(tx, ty) < 0.5 * align_distance_m) continue;  // a loop back: read it further on
    // Odometry starts at heading track[0].th in its own frame; turn it so its travel lies on the truth's.
    const double turn = std::atan2(ty, tx) - std::atan2(oy, ox);
    return Pose2{p0->x, p0->y, std::remainder(track[0].th + turn, 2.0 * std::numbers::pi)};
  }
  return std::nullopt;
}

TrackResult track_walk(const Walk& walk, const Odometry& odo, const TrackingMap& map, const TrackOptions& opt) {
  if (walk.samples.empty()) throw std::invalid_argument("the walk has no readings");
  if (odo.steps.size() != walk.samples.size())
    throw std::invalid_argument("the odometry has " + std::to_string(odo.steps.size()) + " steps for " +
                                std::to_string(walk.samples.size()) + " readings");
  if (!(opt.every_s > 0)) throw std::invalid_argument("the evaluation interval must be positive");
  const std::vector<Pose2> track = integrate_odometry(odo.steps);
  const std::optional<Pose2> truth_start = start_pose_from_truth(walk, track, opt.align_distance_m);
  if (!opt.global && !truth_start)
    throw std::invalid_argument("a known start needs the walk's ground truth at its first reading and at least " +
                                std::to_string(opt.align_distance_m) + " m of travel; use --global for an unknown start");
  if (!opt.global && !map.walkable(truth_start->x, truth_start->y))
    throw std::invalid_argument("the walk starts outside the map's walkable area (the map does not cover the walk)");

  ParticleFilter pf(map, opt.filter);
  TrackResult r;
  r.particles = opt.filter.particles;
  r.update_distance_m = pf.update_distance_m();
  if (truth_start) r.start = *truth_start;
  if (opt.global) {
    pf.init_global();
  } else {
    pf.init_known(*truth_start, opt.start_pos_sd_m, opt.start_heading_sd_rad);
  }
  // Dead reckoning from the same start: the odometry track turned and moved onto it.
  const double turn = truth_start ? truth_start->th - track[0].th : 0.0;
  const double ct = std::cos(turn), st = std::sin(turn);

  const double t0 = walk.samples.front().t;
  double next_epoch = t0;
  std::vector<double> errors, dr_errors;
  for (std::size_t i = 0; i < walk.samples.size(); ++i) {
    const RawSample& s = walk.samples[i];
    pf.step(odo.steps[i], s.components());
    if (s.t + 1e-9 < next_epoch) continue;
    while (next_epoch <= s.t + 1e-9) next_epoch += opt.every_s;
    TrackEpoch e;
    e.t = s.t - t0;
    e.estimate = pf.estimate();
    e.truth = walk.position_of_sample(i);
    const double ox = track[i].x - track[0].x, oy = track[i].y - track[0].y;
    e.dead_reckoning = {r.start.x + ct * ox - st * oy, r.start.y + st * ox + ct * oy};
    e.error_m = e.dead_reckoning_error_m = std::numeric_limits<double>::quiet_NaN();
    if (e.truth) {
      e.error_m = std::hypot(e.estimate.x - e.truth->x, e.estimate.y - e.truth->y);
      errors.push_back(e.error_m);
      if (truth_start) {
        e.dead_reckoning_error_m = distance(e.dead_reckoning, *e.truth);
        dr_errors.push_back(e.dead_reckoning_error_m);
      }
    }
    r.epochs.push_back(e);
  }
  r.summary = summarize_errors(errors, nullptr);
  r.dead_reckoning = summarize_errors(dr_errors, nullptr);
  r.lost_events = pf.lost_events();
  r.filter_updates = pf.updates();
  // Converged: from this epoch on, every scored epoch is within 1 m with a spread under 1 m.
  for (std::size_t k = r.epochs.size(); k-- > 0;) {
    const TrackEpoch& e = r.epochs[k];
    if (!e.truth) continue;
    if (!(e.error_m < 1.0 && e.estimate.spread_m < 1.0 && !e.estimate.lost)) break;
    r.converged_s = e.t;
  }
  return r;
}

}  // namespace lodestone
