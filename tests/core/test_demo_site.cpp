// The demo site behaves like the paper's buildings (Tables III, VII, VIII) and is deterministic.
#include <gtest/gtest.h>

#include <algorithm>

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
  ASSERT_EQ(p.sites.size(), 3u);
  EXPECT_EQ(p.sites[1].site.name, "Street");
  EXPECT_EQ(p.sites[2].site.name, "House (re-survey)");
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

// The re-survey: the house's grid a month later with new noise, the cabinet's obstacle moved; the
// house itself (its fingerprints) is what it was before the re-survey existed.
TEST(DemoSite, TheReSurveyMovesOneCabinetAndLeavesTheHouseAlone) {
  DemoOptions o;
  o.samples_per_cell = 20;
  o.walk_count = 0;
  const Project p = make_demo_project(o);
  const SiteData& house = p.sites[0];
  EXPECT_EQ(house.fingerprints.size(), make_demo_house(o).fingerprints.size());
  for (size_t i = 0; i < house.fingerprints.size(); ++i)
    ASSERT_EQ(house.fingerprints[i].mean, make_demo_house(o).fingerprints[i].mean);
  const SiteData& re = p.sites[2];
  const DemoCabinetMove move = demo_cabinet_move();
  // The kitchen's cabinet rectangle is free now, the new one is an obstacle.
  EXPECT_EQ(re.site.obstacles.size(), house.site.obstacles.size());
  for (const auto& ob : re.site.obstacles) EXPECT_NE(ob, move.old_rect);
  EXPECT_NE(std::find(re.site.obstacles.begin(), re.site.obstacles.end(), move.new_rect), re.site.obstacles.end());
  EXPECT_NE(std::find(house.site.obstacles.begin(), house.site.obstacles.end(), move.old_rect), house.site.obstacles.end());
  // Three more cells where the cabinet stood (its new place covers no cell centre).
  EXPECT_EQ(re.fingerprints.size(), house.fingerprints.size() + 3);
  EXPECT_TRUE(re.walks.empty());
  EXPECT_EQ(re.site.grid_cell_m, house.site.grid_cell_m);
  EXPECT_NEAR(re.fingerprints[0].timestamp - house.fingerprints[0].timestamp, 30 * 86400.0, 1e-6);
  // Far from both places the field is the house's, measured with new noise.
  const Point2 was = move.old_dipole.position, is = move.new_dipole.position;
  int far = 0, changed = 0;
  for (const auto& fp : re.fingerprints) {
    const auto same = std::find_if(house.fingerprints.begin(), house.fingerprints.end(),
                                   [&](const Fingerprint& h) { return h.position == fp.position; });
    if (same == house.fingerprints.end()) continue;
    const double d = value(fp.mean, Component::F) - value(same->mean, Component::F);
    if (std::min(distance(fp.position, was), distance(fp.position, is)) > 2.0) {
      ++far;
      EXPECT_NE(d, 0.0);             // new noise
      EXPECT_LT(std::abs(d), 0.6);   // 20 samples of 0.5 uT noise, twice
    } else if (std::abs(d) > 3.0) {
      ++changed;
    }
  }
  EXPECT_GT(far, 190);   // of 217: all but the cells within 2 m of either place
  EXPECT_GE(changed, 1);   // the cell beside the cabinet's new place
  // Without the move only the noise differs, and the obstacles are the house's.
  const SiteData same = make_demo_resurvey(o, false);
  EXPECT_EQ(same.site.obstacles, house.site.obstacles);
  EXPECT_EQ(same.fingerprints.size(), house.fingerprints.size());
  for (size_t i = 0; i < same.fingerprints.size(); ++i)
    EXPECT_LT(std::abs(value(same.fingerprints[i].mean, Component::F) - value(house.fingerprints[i].mean, Component::F)), 0.6);
}
