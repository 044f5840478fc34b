// Polygons and the site's pixel/metre mapping.
#include <gtest/gtest.h>

#include "survey/site.h"

using namespace lodestone;

TEST(Geometry, ContainsAndArea) {
  const Polygon l = {{0, 0}, {4, 0}, {4, 1}, {1, 1}, {1, 3}, {0, 3}};  // an L shape
  EXPECT_TRUE(contains(l, {0.5, 2.5}));
  EXPECT_TRUE(contains(l, {3.5, 0.5}));
  EXPECT_FALSE(contains(l, {3.0, 2.0}));
  EXPECT_DOUBLE_EQ(polygon_area(l), 6.0);
}

TEST(Geometry, FloorPlanPixelRoundTrip) {
  FloorPlan plan;
  plan.metres_per_pixel = 0.05;
  plan.origin_u_px = 100;
  plan.origin_v_px = 500;
  const Point2 p = plan.to_site(300, 100);
  EXPECT_DOUBLE_EQ(p.x, 10.0);
  EXPECT_DOUBLE_EQ(p.y, 20.0);  // rows grow down, y grows up
  double u = 0, v = 0;
  plan.to_pixel(p, u, v);
  EXPECT_DOUBLE_EQ(u, 300);
  EXPECT_DOUBLE_EQ(v, 100);
}

TEST(Geometry, RoomAndObstacleLookup) {
  Site s;
  s.rooms = {{"A", {{0, 0}, {2, 0}, {2, 2}, {0, 2}}}, {"B", {{2, 0}, {4, 0}, {4, 2}, {2, 2}}}};
  s.obstacles = {{{3, 1}, {4, 1}, {4, 2}, {3, 2}}};
  EXPECT_EQ(s.room_at({1, 1}), 0);
  EXPECT_EQ(s.room_at({3, 0.5}), 1);
  EXPECT_EQ(s.room_at({5, 5}), -1);
  EXPECT_TRUE(s.in_obstacle({3.5, 1.5}));
  EXPECT_EQ(s.room_index("B"), 1);
}
