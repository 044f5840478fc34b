// Experience map: the creation and switching rule, link transforms, loop-closure counting, and
// relaxation pulling a drifting loop together.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "ratslam/experience_map.h"
#include "ratslam/trajectory_metrics.h"

using namespace lodestone;

namespace {

constexpr double kPi = std::numbers::pi;

ExperienceMap make_map(int loops = 10) {
  ExperienceMapParams p;
  p.loops = loops;
  return ExperienceMap(p, 37, 36);
}

}  // namespace

TEST(ExperienceMap, FirstViewCreatesAnExperienceAtTheDeadReckonedPose) {
  ExperienceMap m = make_map();
  m.on_odo({1.0, 2.0, 0.0, 0.0});  // 2 m forward, starting heading 90 deg: +y
  EXPECT_EQ(m.on_view({18, 18, 18}, 0, 0.0, 1.0, 1), ExperienceAction::CreateNode);
  ASSERT_EQ(m.experiences().size(), 1u);
  EXPECT_NEAR(m.experiences()[0].map.x, 0.0, 1e-12);
  EXPECT_NEAR(m.experiences()[0].map.y, 2.0, 1e-12);
  EXPECT_NEAR(m.experiences()[0].map.th, kPi / 2, 1e-12);
  EXPECT_TRUE(m.links().empty());
}

TEST(ExperienceMap, LinksCarryTheOdometricTransform) {
  ExperienceMap m = make_map(0);
  m.on_view({18, 18, 18}, 0, 0.0, 0.0, 0);
  m.on_odo({1.0, 1.0, 0.0, kPi / 2});  // 1 m forward (+y), then turn left to face -x
  m.on_odo({1.0, 0.5, 0.0, 0.0});      // 0.5 m along -x
  EXPECT_EQ(m.on_view({20, 18, 27}, 1, 0.0, 2.0, 2), ExperienceAction::CreateNode);
  ASSERT_EQ(m.links().size(), 1u);
  const ExperienceLink& l = m.links()[0];
  EXPECT_NEAR(l.d_m, std::hypot(0.5, 1.0), 1e-12);
  // Seen from experience 0 (facing +y): the target is 1 m ahead and 0.5 m to the left.
  EXPECT_NEAR(l.heading_rad, std::atan2(0.5, 1.0), 1e-12);
  EXPECT_NEAR(l.facing_rad, kPi / 2, 1e-12);
  EXPECT_NEAR(l.dt_s, 2.0, 1e-12);
  EXPECT_NEAR(m.experiences()[1].map.x, -0.5, 1e-12);
  EXPECT_NEAR(m.experiences()[1].map.y, 1.0, 1e-12);
  EXPECT_NEAR(m.robot_pose().x, -0.5, 1e-12);
}

TEST(ExperienceMap, StaysWhileCloseAndCreatesWhenThePoseCellsMove) {
  ExperienceMap m = make_map();
  m.on_view({18, 18, 18}, 0, 0.0, 0.0, 0);
  EXPECT_EQ(m.on_view({19, 18.5, 18}, 0, 0.0, 0.1, 1), ExperienceAction::None);  // 1.1 cells
  EXPECT_EQ(m.on_view({20.5, 18, 18}, 0, 0.0, 0.2, 2), ExperienceAction::CreateNode);  // 2.5 cells
  EXPECT_EQ(m.on_view({18, 18, 20.5}, 0, 0.0, 0.3, 3), ExperienceAction::CreateNode);  // theta cells count too
  EXPECT_EQ(m.on_view({18, 18, 20.5}, 1, 0.0, 0.4, 4), ExperienceAction::CreateNode);  // new template
  EXPECT_EQ(m.experiences().size(), 4u);
  EXPECT_EQ(m.links().size(), 3u);
  EXPECT_EQ(m.loop_closures(), 0u);
}

TEST(ExperienceMap, RevisitClosesALoopOnceThenSwitchesOverTheLink) {
  ExperienceMap m = make_map();
  m.on_view({10, 10, 18}, 0, 0.0, 0, 0);
  m.on_odo({1, 1, 0, 0});
  m.on_view({14, 10, 18}, 1, 0.0, 1, 1);
  m.on_odo({1, 1, 0, 0});
  m.on_view({18, 10, 18}, 2, 0.0, 2, 2);
  m.on_odo({1, 1, 0, 0});
  // Template 0 again, the pose cells near experience 0: a new link 2 -> 0 closes the loop.
  EXPECT_EQ(m.on_view({10.5, 10, 18}, 0, 0.0, 3, 3), ExperienceAction::CreateEdge);
  EXPECT_EQ(*m.current(), 0u);
  EXPECT_EQ(m.loop_closures(), 1u);
  // On to template 1 near experience 1: 0 -> 1 exists, so it is a switch, not a new closure.
  EXPECT_EQ(m.on_view({14.2, 10, 18}, 1, 0.0, 4, 4), ExperienceAction::SetNode);
  EXPECT_EQ(*m.current(), 1u);
  // Template 1 with the pose cells far from experience 1: a new experience of template 1.
  EXPECT_EQ(m.on_view({25, 25, 18}, 1, 0.0, 5, 5), ExperienceAction::CreateNode);
  EXPECT_EQ(m.experiences().size(), 4u);
  EXPECT_EQ(m.links().size(), 4u);
  EXPECT_EQ(m.loop_closures(), 1u);
  EXPECT_EQ(m.revisits(), 2u);
}

// Two laps of a 10 m square with a heading drift of 0.01 rad per step; the pose cells (given
// here as the true pose in cells) recognise the first lap's places on the second lap. The
// dead-reckoned map misses by metres; relaxation must shrink the loop-closure residual and the
// error of the experience positions.
TEST(ExperienceMap, RelaxationReducesTheErrorOfADriftingLoop) {
  auto run = [](int loops) {
    ExperienceMap m = make_map(loops);
    std::vector<Point2> truth_of_exp;
    const int per_side = 20, per_lap = 4 * per_side;
    const double step = 0.5;
    double x = 0, y = 0, th = kPi / 2;  // the map starts facing +y
    for (int k = 0; k < 2 * per_lap; ++k) {
      const bool corner = k % per_side == per_side - 1;
      const double dth = corner ? -kPi / 2 : 0.0;
      m.on_odo({0.5, step, 0.0, dth + 0.01});
      x += step * std::cos(th);
      y += step * std::sin(th);
      th += dth;
      const int place = (k + 1) % per_lap;
      const PoseCellPose pc{18 + x / 0.5, 18 + y / 0.5, std::fmod(th / (2 * kPi) * 36 + 360, 36.0)};
      const std::size_t before = m.experiences().size();
      m.on_view(pc, static_cast<std::size_t>(place), 0.0, 0.5 * k, static_cast<std::size_t>(k));
      if (m.experiences().size() > before) truth_of_exp.push_back({x, y});
    }
    std::vector<Point2> est;
    for (const auto& e : m.experiences()) est.push_back({e.map.x, e.map.y});
    return std::tuple{m.link_error(), absolute_trajectory_error(est, truth_of_exp), m.loop_closures(), m.revisits()};
  };
  const auto [err0, ate0, closures0, revisits0] = run(0);
  const auto [err10, ate10, closures10, revisits10] = run(10);
  // The second lap is recognised: one new link closes the loop, then the lap follows old links.
  EXPECT_EQ(closures0, 1u);
  EXPECT_EQ(closures10, 1u);
  EXPECT_GE(revisits0, 79u);
  EXPECT_EQ(revisits10, revisits0);  // relaxation moves positions, never decisions
  EXPECT_GT(err0, 1.0);       // metres of disagreement without relaxation
  EXPECT_LT(err10, 0.1 * err0);
  EXPECT_LT(ate10, 0.5 * ate0);
}

TEST(ExperienceMap, RejectsBadParameters) {
  ExperienceMapParams p;
  p.correction = 1.5;
  EXPECT_THROW(ExperienceMap(p, 37, 36), std::invalid_argument);
}
