// The demo robot run (core/sim/robot_run): deterministic, its odometry integrates back to the truth
// without noise, and geomagnetic RatSLAM with the default parameters beats odometry alone on it.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <set>
#include <stdexcept>

#include "ratslam/ratslam.h"
#include "sim/robot_run.h"

using namespace lodestone;

namespace {

std::vector<std::optional<Point2>> truth_of(const RobotRun& run) {
  std::vector<std::optional<Point2>> t;
  for (const Pose2& p : run.truth) t.push_back(Point2{p.x, p.y});
  return t;
}

}  // namespace

TEST(RobotRun, DeterministicFromTheSeed) {
  const DemoField field;
  RobotRunOptions o;
  o.laps = 1;
  const RobotRun a = make_robot_run(field, o), b = make_robot_run(field, o);
  ASSERT_EQ(a.samples.size(), b.samples.size());
  for (size_t i = 0; i < a.samples.size(); ++i) {
    EXPECT_EQ(a.samples[i].mag, b.samples[i].mag);
    EXPECT_EQ(a.v[i], b.v[i]);
  }
  o.seed = 2;
  const RobotRun c = make_robot_run(field, o);
  EXPECT_NE(a.samples[10].mag, c.samples[10].mag);
  o.laps = 0;
  EXPECT_THROW(make_robot_run(field, o), std::invalid_argument);
}

TEST(RobotRun, LapsCloseAndNoiselessOdometryIsTheTruth) {
  const DemoField field;
  RobotRunOptions o;
  o.laps = 2;
  o.v_noise_m_s = o.w_noise_rad_s = 0.0;
  o.gyro_scale = 1.0;
  const RobotRun run = make_robot_run(field, o);
  // 5 Hz, time stamps regular, the route ends where it started.
  EXPECT_NEAR(run.t[1] - run.t[0], 0.2, 1e-12);
  EXPECT_NEAR(run.truth.back().x, robot_route().front().x, 1e-9);
  EXPECT_NEAR(run.truth.back().y, robot_route().front().y, 1e-9);
  // Every true position is inside a room of the house.
  DemoOptions demo;
  demo.samples_per_cell = 1;
  demo.walk_count = 0;
  const SiteData house = make_demo_house(demo);
  for (const Pose2& p : run.truth) EXPECT_GE(house.site.room_at({p.x, p.y}), 0) << p.x << "," << p.y;
  // Exact odometry integrates to the truth (up to the start pose).
  const Pose2 start = run.truth.front();
  const std::vector<Pose2> odo = integrate_odometry(run.odometry.steps, start);
  ASSERT_EQ(odo.size(), run.truth.size());
  for (size_t k = 0; k < odo.size(); k += 50) {
    EXPECT_NEAR(odo[k].x, run.truth[k].x, 1e-9);
    EXPECT_NEAR(odo[k].y, run.truth[k].y, 1e-9);
  }
  EXPECT_EQ(run.walk().poses.size(), run.samples.size());
}

TEST(RobotRun, RatSlamBeatsOdometryOnTheDemoRobot) {
  const DemoField field;
  const RobotRun run = make_robot_run(field, RobotRunOptions{});
  const RatSlamParams params;
  RatSlam slam(params, make_magnetic_local_view(params.local_view));
  run_ratslam(slam, run.t, run.odometry.steps, &run.samples);
  const RatSlamReport r = make_report(slam, truth_of(run));
  std::printf("demo robot (4 laps, seed 1, %zu steps): templates %zu, experiences %zu, links %zu, loop closures %zu, "
              "false matches %.1f %%, ATE odometry %.3f m, RatSLAM %.3f m (online %.3f m)\n",
              r.steps, r.templates, r.experiences, r.links, r.loop_closures, r.false_match_pct, r.ate_odometry_m,
              r.ate_ratslam_m, r.ate_ratslam_online_m);
  EXPECT_GT(r.loop_closures, 5u);
  EXPECT_GT(r.ate_odometry_m, 0.5);  // the gyro scale error makes real drift
  EXPECT_LT(r.ate_ratslam_m, 0.7 * r.ate_odometry_m);
}

TEST(RobotRun, ThePapersFourRunsLastTheirDurationInsideTheHouse) {
  const DemoField field;
  DemoOptions demo;
  demo.samples_per_cell = 1;
  demo.walk_count = 0;
  const SiteData house = make_demo_house(demo);
  const std::vector<RobotRunOptions> runs = paper_robot_runs(1);
  ASSERT_EQ(runs.size(), 4u);
  const double minutes[] = {15, 15, 15, 30};
  std::vector<std::set<int>> rooms(runs.size());
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const RobotRun run = make_robot_run(field, runs[i]);
    for (const Pose2& p : run.truth) rooms[i].insert(house.site.room_at({p.x, p.y}));
    EXPECT_EQ(run.name, runs[i].name);
    EXPECT_EQ(run.samples.size(), static_cast<std::size_t>(minutes[i] * 60 * 5) + 1) << run.name;
    EXPECT_NEAR(run.t.back(), minutes[i] * 60.0, 1e-6);
    for (std::size_t k = 0; k < run.truth.size(); k += 10)
      ASSERT_GE(house.site.room_at({run.truth[k].x, run.truth[k].y}), 0) << run.name << " at step " << k;
  }
  // Up and down covers only part of the house; the all-rooms run reaches every room.
  EXPECT_LT(rooms[0].size(), rooms[3].size());
  EXPECT_GE(rooms[3].size(), 6u);
}

TEST(RobotRun, RatSlamBeatsOdometryOnThePapersAllRoomsRun) {
  const DemoField field;
  const RobotRun run = make_robot_run(field, paper_robot_runs(1)[3]);
  const RatSlamParams params;
  RatSlam slam(params, make_magnetic_local_view(params.local_view));
  run_ratslam(slam, run.t, run.odometry.steps, &run.samples);
  const RatSlamReport r = make_report(slam, truth_of(run));
  std::printf("%s (%zu steps): loop closures %zu, ATE odometry %.3f m, RatSLAM %.3f m\n", run.name.c_str(), r.steps,
              r.loop_closures, r.ate_odometry_m, r.ate_ratslam_m);
  EXPECT_GT(r.loop_closures, 5u);
  EXPECT_LT(r.ate_ratslam_m, r.ate_odometry_m);
}

TEST(RobotRun, RejectsARouteOfOnePoint) {
  RobotRunOptions o;
  o.route = {{1.0, 1.0}};
  EXPECT_THROW(make_robot_run(DemoField{}, o), std::invalid_argument);
}
