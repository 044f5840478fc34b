// Ground truth of walks: waypoint interpolation in time, poses per sample.
#include <gtest/gtest.h>

#include "survey/walk.h"

using namespace lodestone;

TEST(Walk, InterpolatesWaypointsInTime) {
  Walk w;
  w.waypoints = {{0.0, {0, 0}}, {10.0, {10, 0}}, {20.0, {10, 5}}};
  for (double t : {-1.0, 0.0, 5.0, 15.0, 20.0, 21.0}) {
    RawSample s;
    s.t = t;
    w.samples.push_back(s);
  }
  EXPECT_FALSE(w.position_of_sample(0).has_value());  // before the first waypoint
  EXPECT_EQ(*w.position_of_sample(1), (Point2{0, 0}));
  EXPECT_EQ(*w.position_of_sample(2), (Point2{5, 0}));
  EXPECT_EQ(*w.position_of_sample(3), (Point2{10, 2.5}));
  EXPECT_EQ(*w.position_of_sample(4), (Point2{10, 5}));
  EXPECT_FALSE(w.position_of_sample(5).has_value());
}

TEST(Walk, PosesWinOverWaypoints) {
  Walk w;
  w.samples.resize(2);
  w.poses = {{1, 1}, {2, 2}};
  w.waypoints = {{0.0, {9, 9}}};
  EXPECT_EQ(*w.position_of_sample(1), (Point2{2, 2}));
}
