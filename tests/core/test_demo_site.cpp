// The demo site behaves like the paper's buildings (Tables III, VII, VIII) and is deterministic.
#include <gtest/gtest.h>

#include "fingerprint/field_statistics.h"
#include "sim/demo_site.h"
#include "survey/unsurveyed_cells.h"

using namespace lodestone;

TEST(DemoSite, EarthFieldMatchesTheSite) {
  const Vec3 b = DemoField::earth_field();
  EXPECT_NEAR(b.norm(), 48.7, 1e-9);
  EXPECT_NEAR(std::atan2(-b.z(), std::hypot(b.x(), b.y())) * 180 / 3.14159265358979, 66.4, 1e-6);
}

TEST(DemoSite, IndoorAndOutdoorVariabilityLikeTablesVIIAndVIII) {
  DemoOptions o;
  o.samples_per_cell = 20;
  const Project p = make_demo_project(o);
  ASSERT_EQ(p.sites.size(), 2u);
  const auto& house = p.sites[0];
  EXPECT_GT(house.fingerprints.size(), 180u);  // about 14 x 16 m at 1 m, minus cabinets
  const auto in = field_statistics(house.fingerprints);
  for (Component c : {Component::Xs, Component::Ys, Component::Zs}) {
    EXPECT_GT(in[static_cast<int>(c)].stddev, 3.5) << component_name(c);
    EXPECT_LT(in[static_cast<int>(c)].stddev, 8.5) << component_name(c);
  }
  const auto out = field_statistics(p.sites[1].fingerprints);
  for (Component c : {Component::Xs, Component::Ys, Component::Zs}) {
    EXPECT_LT(out[static_cast<int>(c)].stddev, 4.0) << component_name(c);
  }
  for (const auto& fp : house.fingerprints) {
    EXPECT_FALSE(house.site.in_obstacle(fp.position));
    EXPECT_FALSE(fp.room.empty());
    EXPECT_EQ(fp.sample_count, 20);
    // Sensor noise of Table III: about 0.5 uT per axis.
    EXPECT_NEAR(fp.stddev[static_cast<int>(Component::Xs)], 0.5, 0.3);
  }
}

TEST(DemoSite, DeterministicFromTheSeed) {
  DemoOptions o;
  o.samples_per_cell = 5;
  const auto a = make_demo_house(o), b = make_demo_house(o);
  ASSERT_EQ(a.fingerprints.size(), b.fingerprints.size());
  for (size_t i = 0; i < a.fingerprints.size(); ++i) EXPECT_EQ(a.fingerprints[i].mean, b.fingerprints[i].mean);
  o.seed = 2;
  const auto c = make_demo_house(o);
  EXPECT_NE(a.fingerprints[0].mean, c.fingerprints[0].mean);
}

TEST(DemoSite, WalksHaveGroundTruthAndGravity) {
  DemoOptions o;
  o.samples_per_cell = 2;
  const auto house = make_demo_house(o);
  ASSERT_EQ(house.walks.size(), 2u);
  for (const auto& w : house.walks) {
    EXPECT_GT(w.samples.size(), 200u);
    EXPECT_GE(w.waypoints.size(), 5u);
    for (size_t i = 0; i < w.samples.size(); ++i) {
      ASSERT_TRUE(w.samples[i].accel.has_value());
      const auto p = w.position_of_sample(i);
      ASSERT_TRUE(p.has_value());
      EXPECT_GE(house.site.room_at(*p), 0);
    }
  }
}

TEST(DemoSite, UnsurveyedCellsAreTheCabinetsAndTheGaps) {
  DemoOptions o;
  o.samples_per_cell = 2;
  o.walk_count = 0;
  SiteData house = make_demo_house(o);
  Bounds area;
  for (const auto& fp : house.fingerprints) area.extend(fp.position);
  // 3 + 2 + 2 cells of built-in cabinets and wardrobes (Figure 7's slashes).
  EXPECT_EQ(unsurveyed_cells(house, area).size(), 7u);
  house.fingerprints.erase(house.fingerprints.begin());
  EXPECT_EQ(unsurveyed_cells(house, area).size(), 8u);
}
