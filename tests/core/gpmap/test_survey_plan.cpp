// Survey plans: coverage of the walkable area by the map's sd, the suggestions (unmeasured, the
// least known first, spread), the plan without a map, and options out of range.
#include <cmath>
#include <set>
#include <utility>

#include <gtest/gtest.h>

#include "gpmap/gp_site_map.h"
#include "gpmap/survey_plan.h"
#include "sim/demo_site.h"

namespace lodestone {
namespace {

const SiteData& house() {
  static const SiteData sd = [] {
    DemoOptions o;
    o.samples_per_cell = 20;
    o.keep_raw_samples = false;
    o.walk_count = 0;
    return make_demo_house(o);
  }();
  return sd;
}

// The house with the fingerprints of its east half (x > 7) removed.
SiteData west_half() {
  SiteData sd = house();
  std::erase_if(sd.fingerprints, [](const Fingerprint& fp) { return fp.position.x > 7; });
  return sd;
}

std::set<std::pair<long, long>> measured_cells(const SiteData& sd) {
  std::set<std::pair<long, long>> cells;
  for (const auto& fp : sd.fingerprints)
    cells.insert({static_cast<long>(std::floor(fp.position.x)), static_cast<long>(std::floor(fp.position.y))});
  return cells;
}

TEST(SurveyPlan, AFullySurveyedHouseIsKnownAndHasNothingLeftToMeasure) {
  const SiteGpMap m = build_site_gp_map(house(), Component::F);
  const SurveyPlan plan = plan_survey(house(), &m.map, {});
  EXPECT_EQ(plan.cells_walkable, static_cast<int>(house().fingerprints.size()));
  EXPECT_EQ(plan.cells_measured, plan.cells_walkable);
  EXPECT_TRUE(plan.suggestions.empty());
  // Every cell holds a 20-sample mean: the map knows the field there far better than 1.5 uT...
  EXPECT_GT(plan.coverage_pct, 95.0);
  // ...but not to a hundredth of a uT: the coverage follows the target.
  SurveyPlanOptions tight;
  tight.target_sd_ut = 0.01;
  EXPECT_LT(plan_survey(house(), &m.map, tight).coverage_pct, 5.0);
}

TEST(SurveyPlan, HalfASurveyAsksForTheOtherHalfLeastKnownFirst) {
  const SiteData sd = west_half();
  const SiteGpMap m = build_site_gp_map(sd, Component::F);
  SurveyPlanOptions o;
  o.count = 8;
  o.min_separation_m = 2.0;
  const SurveyPlan plan = plan_survey(sd, &m.map, o);
  EXPECT_EQ(plan.cells_walkable, static_cast<int>(house().fingerprints.size()));
  EXPECT_EQ(plan.cells_measured, static_cast<int>(sd.fingerprints.size()));
  // The east half is far beyond a length-scale of the west: mostly unknown.
  EXPECT_LT(plan.coverage_pct, 75.0);
  EXPECT_GT(plan.coverage_pct, 25.0);
  ASSERT_EQ(plan.suggestions.size(), 8u);
  const auto measured = measured_cells(sd);
  const auto all = walkable_points(sd.site, sd.fingerprints, 1.0);
  double max_unmeasured_sd = 0;
  for (const auto& p : m.map.predict_many(all)) max_unmeasured_sd = std::max(max_unmeasured_sd, p.sd_ut);
  for (size_t i = 0; i < plan.suggestions.size(); ++i) {
    const SurveySuggestion& s = plan.suggestions[i];
    EXPECT_GT(s.position.x, 7.0) << "a suggestion in the measured half";
    EXPECT_FALSE(measured.count({static_cast<long>(std::floor(s.position.x)), static_cast<long>(std::floor(s.position.y))}));
    EXPECT_GE(sd.site.room_at(s.position), 0);
    EXPECT_EQ(s.room, sd.site.rooms[static_cast<size_t>(sd.site.room_at(s.position))].name);
    EXPECT_FALSE(sd.site.in_obstacle(s.position));
    EXPECT_NEAR(s.sd_ut, m.map.predict(s.position.x, s.position.y).sd_ut, 1e-6);
    if (i > 0) {
      EXPECT_LE(s.sd_ut, plan.suggestions[i - 1].sd_ut);   // largest sd first
    }
    for (size_t j = 0; j < i; ++j) EXPECT_GE(distance(s.position, plan.suggestions[j].position), 2.0 - 1e-9);
  }
  // The first is the least known cell of the site.
  EXPECT_NEAR(plan.suggestions.front().sd_ut, max_unmeasured_sd, 1e-6);

  // The east half is all at the prior's sd: a plan by sd alone would list neighbouring cells 1 m
  // apart; counting each suggestion as measured spreads them by more than a length-scale.
  const SurveyPlan spread = plan_survey(sd, &m.map, {});
  ASSERT_EQ(spread.suggestions.size(), 5u);
  double closest = 1e9;
  for (size_t i = 0; i < 5; ++i)
    for (size_t j = 0; j < i; ++j)
      closest = std::min(closest, distance(spread.suggestions[i].position, spread.suggestions[j].position));
  EXPECT_GT(closest, m.map.hyper().length_scale_m);
  for (const auto& s : spread.suggestions) EXPECT_GT(s.sd_ut, 0.8 * max_unmeasured_sd);
}

TEST(SurveyPlan, WithoutAMapTheFirstCellsSpreadOverTheSite) {
  SiteData sd = house();
  sd.fingerprints.clear();
  SurveyPlanOptions o;
  o.count = 4;
  const SurveyPlan empty = plan_survey(sd, nullptr, o);
  EXPECT_EQ(empty.cells_measured, 0);
  EXPECT_EQ(empty.coverage_pct, 0.0);
  ASSERT_EQ(empty.suggestions.size(), 4u);
  // The first in the middle of the house (7, 8), the next ones far from it and from each other.
  EXPECT_LT(distance(empty.suggestions[0].position, {7, 8}), 1.5);
  for (size_t i = 1; i < 4; ++i) EXPECT_GT(distance(empty.suggestions[i].position, empty.suggestions[0].position), 6.0);
  for (const auto& s : empty.suggestions) EXPECT_TRUE(std::isnan(s.sd_ut));

  // Two fingerprints in the living room's corner: the next cell is the far corner of the house.
  sd.fingerprints = {house().fingerprints[0], house().fingerprints[1]};
  const SurveyPlan two = plan_survey(sd, nullptr, o);
  EXPECT_EQ(two.cells_measured, 2);
  ASSERT_FALSE(two.suggestions.empty());
  EXPECT_GT(distance(two.suggestions[0].position, sd.fingerprints[0].position), 17.0);
}

TEST(SurveyPlan, NoWalkableCellIsAnEmptyPlanAndBadOptionsAreRefused) {
  SiteData bare;   // no rooms, no readings
  const SurveyPlan p = plan_survey(bare, nullptr, {});
  EXPECT_EQ(p.cells_walkable, 0);
  EXPECT_TRUE(p.suggestions.empty());
  EXPECT_EQ(p.coverage_pct, 0.0);
  SurveyPlanOptions bad;
  bad.target_sd_ut = 0;
  EXPECT_THROW(plan_survey(house(), nullptr, bad), std::invalid_argument);
  bad = {};
  bad.target_sd_ut = std::nan("");
  EXPECT_THROW(plan_survey(house(), nullptr, bad), std::invalid_argument);
  bad = {};
  bad.count = -1;
  EXPECT_THROW(plan_survey(house(), nullptr, bad), std::invalid_argument);
  bad = {};
  bad.component = Component::H;
  const SiteGpMap m = build_site_gp_map(house(), Component::F);
  EXPECT_THROW(plan_survey(house(), &m.map, bad), std::invalid_argument);
}

}  // namespace
}  // namespace lodestone
