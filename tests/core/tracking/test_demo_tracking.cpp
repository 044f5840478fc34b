// The demo-house target: the demo's walks given a walking person's IMU (sim/walking_imu:
// a step bounce, a biased gyroscope), tracked with pedestrian dead reckoning on the house's GP
// map from its fingerprints: within 1 m mean from a known start, and found from an unknown one.
#include <gtest/gtest.h>

#include "motion/odometry.h"
#include "sim/demo_site.h"
#include "sim/walking_imu.h"
#include "tracking/track_run.h"
#include "tracking/tracking_map.h"

namespace lodestone {
namespace {

struct Demo {
  Project project = make_demo_project();
  const SiteData& house = *project.find_site("House");
  TrackingMap map = [this] {
    TrackMapInput in;
    in.site = house.site;
    in.fingerprints = house.fingerprints;
    return build_tracking_map(in, TrackMapKind::Gp, {Component::F});
  }();
};

const Demo& demo() {
  static const Demo d;
  return d;
}

Walk walker(std::size_t k) {
  Walk w = demo().house.walks.at(k);
  add_walking_imu(w, WalkingImuParams{}, 100 + k);
  return w;
}

TEST(DemoTracking, PdrFindsTheWalkersSteps) {
  const Walk w = walker(0);
  const Odometry odo = pdr_odometry(w, OdometryParams{});
  // 0.65 m strides against PDR's assumed 0.7 m: the step count is the walk's length / 0.65.
  double length = 0;
  for (std::size_t i = 1; i < w.samples.size(); ++i)
    if (auto a = w.position_of_sample(i - 1), b = w.position_of_sample(i); a && b) length += distance(*a, *b);
  EXPECT_NEAR(static_cast<double>(odo.steps_detected), length / 0.65, 0.1 * length / 0.65);
}

TEST(DemoTracking, TheSimulatedWalkerIsTrackedWithinAMetreFromAKnownStart) {
  for (std::size_t k = 0; k < demo().house.walks.size(); ++k) {
    const Walk w = walker(k);
    const TrackResult r = track_walk(w, pdr_odometry(w, OdometryParams{}), demo().map, TrackOptions{});
    ASSERT_GT(r.summary.n, 10) << k;
    EXPECT_LT(r.summary.mean_m, 1.0) << w.name;
    EXPECT_LT(r.summary.mean_m, r.dead_reckoning.mean_m) << w.name;
  }
}

TEST(DemoTracking, TheSimulatedWalkerIsFoundFromAnUnknownStart) {
  const Walk w = walker(0);
  TrackOptions o;
  o.global = true;
  o.filter.particles = 20000;
  const TrackResult r = track_walk(w, pdr_odometry(w, OdometryParams{}), demo().map, o);
  EXPECT_TRUE(r.converged_s.has_value()) << "mean " << r.summary.mean_m;
}

}  // namespace
}  // namespace lodestone
