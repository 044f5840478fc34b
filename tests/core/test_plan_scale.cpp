// Floor-plan scale maths by known answers: two-point scale, the short-reference warnings,
// re-scaling, moving the origin and turning the axis keep every point on its plan pixel; the axis
// rotation's known answers and round trips; difference maps and site
// summaries on hand-made surveys.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "field/difference_map.h"
#include "survey/plan_scale.h"
#include "survey/site_summary.h"

using namespace lodestone;

namespace {

FloorPlan plan_0_02() {
  FloorPlan p;
  p.width_px = 4000;
  p.height_px = 3000;
  p.metres_per_pixel = 0.02;
  p.origin_u_px = 100;
  p.origin_v_px = 900;
  return p;
}

Fingerprint fp_at(double x, double y, double f) {
  Fingerprint fp;
  fp.position = {x, y};
  fp.mean.fill(std::nan(""));
  fp.mean[static_cast<int>(Component::F)] = f;
  return fp;
}

// A scaled site holding one of every positioned thing a re-frame must move: a fingerprint at
// (2, 3) m, which is plan pixel (100 + 2/0.02, 900 - 3/0.02) = (200, 750), a room, an obstacle,
// a walk's waypoints and poses, and the grid origin.
SiteData site_with_every_kind_of_point() {
  SiteData sd;
  sd.site.plan = plan_0_02();
  sd.fingerprints.push_back(fp_at(2, 3, 50));
  sd.site.rooms.push_back({"Hall", {{0, 0}, {4, 0}, {4, 2}, {0, 2}}});
  sd.site.obstacles.push_back({{1, 1}, {2, 1}, {2, 2}});
  Walk w;
  w.waypoints = {{0.0, {2, 3}}, {1.0, {4, 2}}};
  w.poses = {{-2, 1}};
  sd.walks.push_back(w);
  sd.site.grid_origin = {0.5, -0.5};
  return sd;
}

}  // namespace

TEST(PlanScale, TwoPointScaleKnownAnswer) {
  // 300-400-500 triangle: 500 px for 10 m.
  const ScaleReference ref{{100, 200}, {400, 600}, 10.0};
  EXPECT_DOUBLE_EQ(metres_per_pixel_from(ref), 0.02);
  const ScaleCheck c = check_scale_reference(ref, 4000);
  EXPECT_DOUBLE_EQ(c.length_px, 500.0);
  EXPECT_DOUBLE_EQ(c.plan_fraction, 0.125);
  EXPECT_FALSE(c.short_reference());
  EXPECT_DOUBLE_EQ(c.click_error_fraction, 2.0 / 500.0);
}

TEST(PlanScale, ShortReferencesAreFlagged) {
  const ScaleReference ref{{100, 200}, {400, 600}, 10.0};
  EXPECT_TRUE(check_scale_reference(ref, 6000).shorter_than_10pct);   // 500 / 6000 = 8.3 %
  EXPECT_FALSE(check_scale_reference(ref, 6000).shorter_than_5m);
  const ScaleReference doorway{{100, 200}, {400, 600}, 4.0};
  EXPECT_TRUE(check_scale_reference(doorway, 4000).shorter_than_5m);
  EXPECT_FALSE(check_scale_reference(doorway, 4000).shorter_than_10pct);
  EXPECT_TRUE(check_scale_reference(doorway, 4000).short_reference());
  // Unknown plan width: only the distance rule applies.
  EXPECT_FALSE(check_scale_reference(ref, 0).shorter_than_10pct);
}

TEST(PlanScale, BadReferencesAreRejected) {
  EXPECT_THROW(metres_per_pixel_from({{10, 10}, {10.5, 10}, 5.0}), std::invalid_argument);
  EXPECT_THROW(metres_per_pixel_from({{0, 0}, {100, 0}, 0.0}), std::invalid_argument);
  EXPECT_THROW(metres_per_pixel_from({{0, 0}, {100, 0}, -3.0}), std::invalid_argument);
  EXPECT_THROW(metres_per_pixel_from({{0, 0}, {100, 0}, std::nan("")}), std::invalid_argument);
  EXPECT_THROW(with_scale(plan_0_02(), 0.0), std::invalid_argument);
}

TEST(PlanScale, RescaleKeepsPointsOnTheirPlanPixels) {
  SiteData sd = site_with_every_kind_of_point();
  sd.site.grid_cell_m = 1.0;

  reframe_site(sd, with_scale(sd.site.plan, 0.025));  // the plan was 25 % bigger than thought
  EXPECT_NEAR(sd.site.plan.metres_per_pixel, 0.025, 1e-12);
  EXPECT_NEAR(sd.fingerprints[0].position.x, 2.5, 1e-12);
  EXPECT_NEAR(sd.fingerprints[0].position.y, 3.75, 1e-12);
  double u = 0, v = 0;
  sd.site.plan.to_pixel(sd.fingerprints[0].position, u, v);
  EXPECT_NEAR(u, 200.0, 1e-9);
  EXPECT_NEAR(v, 750.0, 1e-9);
  EXPECT_NEAR(sd.site.rooms[0].outline[2].x, 5.0, 1e-12);
  EXPECT_NEAR(sd.site.rooms[0].outline[2].y, 2.5, 1e-12);
  EXPECT_NEAR(sd.site.obstacles[0][1].x, 2.5, 1e-12);
  EXPECT_NEAR(sd.walks[0].waypoints[1].position.x, 5.0, 1e-12);
  EXPECT_NEAR(sd.walks[0].poses[0].x, -2.5, 1e-12);
  EXPECT_NEAR(sd.site.grid_origin.x, 0.625, 1e-12);
  EXPECT_NEAR(sd.site.grid_cell_m, 1.0, 1e-12);  // a metric size: not scaled with the plan
}

TEST(PlanScale, AFarOriginKeepsTheGridOffsetWithinOneCell) {
  // Moving the origin to a far corner shifts everything by tens of metres; the grid's lines stay on
  // their pixels, but its offset is the equivalent one in [0, cell), not -57.3 m.
  SiteData sd = site_with_every_kind_of_point();
  sd.site.grid_cell_m = 0.5;
  sd.site.grid_origin = {0.25, 0.1};
  const FloorPlan before = sd.site.plan;
  reframe_site(sd, with_origin(sd.site.plan, PlanPixel{before.origin_u_px + 2865.0, before.origin_v_px - 1000.0}));
  const Point2 kept = reframe_point(before, sd.site.plan, {0.25, 0.1});
  EXPECT_LT(kept.x, -50.0);  // the old offset moved by the new origin
  for (double c : {sd.site.grid_origin.x, sd.site.grid_origin.y}) {
    EXPECT_GE(c, 0.0);
    EXPECT_LT(c, 0.5);
  }
  EXPECT_NEAR(std::remainder(kept.x - sd.site.grid_origin.x, 0.5), 0.0, 1e-9);
  EXPECT_NEAR(std::remainder(kept.y - sd.site.grid_origin.y, 0.5), 0.0, 1e-9);
}

TEST(PlanScale, MovingTheOriginShiftsEveryPoint) {
  SiteData sd;
  sd.site.plan = plan_0_02();
  sd.fingerprints.push_back(fp_at(2, 3, 50));
  sd.site.rooms.push_back({"Hall", {{2, 3}, {4, 3}, {4, 5}}});
  reframe_site(sd, with_origin(sd.site.plan, {200, 750}));  // the fingerprint's pixel
  EXPECT_NEAR(sd.fingerprints[0].position.x, 0.0, 1e-12);
  EXPECT_NEAR(sd.fingerprints[0].position.y, 0.0, 1e-12);
  EXPECT_NEAR(sd.site.rooms[0].outline[2].x, 2.0, 1e-12);
  EXPECT_NEAR(sd.site.rooms[0].outline[2].y, 2.0, 1e-12);
  EXPECT_DOUBLE_EQ(sd.site.plan.origin_u_px, 200.0);
}

TEST(PlanScale, UnscaledPlansLeavePositionsAlone) {
  FloorPlan unscaled;
  EXPECT_EQ(reframe_point(unscaled, plan_0_02(), {1.5, 2.5}), (Point2{1.5, 2.5}));
}

TEST(PlanAxis, RotationKnownAnswers) {
  FloorPlan p = plan_0_02();  // origin (100, 900), 0.02 m/px
  // Rotation 0 is today's frame, bit for bit: x right, y up.
  EXPECT_EQ(p.to_site(150, 900), (Point2{1.0, 0.0}));
  EXPECT_EQ(p.to_site(100, 850), (Point2{0.0, 1.0}));
  // Rotation 90: the site +x axis points up on screen, +y left.
  p.rotation_deg = 90;
  EXPECT_EQ(p.to_site(100, 850), (Point2{1.0, 0.0}));   // 50 px above the origin: x = +1 m
  EXPECT_EQ(p.to_site(50, 900), (Point2{0.0, 1.0}));    // 50 px left: y = +1 m
  EXPECT_EQ(p.to_site(150, 900), (Point2{0.0, -1.0}));  // 50 px right: y = -1 m
  // Rotation 30: one metre along +x is 50 px at 30 degrees above the image's rightward direction.
  p.rotation_deg = 30;
  double u = 0, v = 0;
  p.to_pixel({1.0, 0.0}, u, v);
  EXPECT_NEAR(u, 100 + 50 * std::sqrt(3.0) / 2, 1e-9);
  EXPECT_NEAR(v, 900 - 25.0, 1e-9);
  p.to_pixel({0.0, 1.0}, u, v);  // +y at 120 degrees
  EXPECT_NEAR(u, 100 - 25.0, 1e-9);
  EXPECT_NEAR(v, 900 - 50 * std::sqrt(3.0) / 2, 1e-9);
  // -90 and 270 are the same frame.
  FloorPlan a = plan_0_02(), b = plan_0_02();
  a.rotation_deg = -90;
  b.rotation_deg = 270;
  EXPECT_EQ(a.to_site(123, 456), b.to_site(123, 456));
  EXPECT_EQ(a.to_site(150, 900), (Point2{0.0, 1.0}));  // x down on screen, y right
}

TEST(PlanAxis, ToSiteAndToPixelAreInverses) {
  for (const double rot : {0.0, 12.5, 90.0, 137.0, 180.0, 233.3, 270.0, 359.9, -45.0}) {
    FloorPlan p = plan_0_02();
    p.rotation_deg = rot;
    for (const Point2 px : {Point2{0, 0}, Point2{100, 900}, Point2{3999.5, 12.25}, Point2{-40, 3100}}) {
      const Point2 site = p.to_site(px.x, px.y);
      double u = 0, v = 0;
      p.to_pixel(site, u, v);
      EXPECT_NEAR(u, px.x, 1e-9) << rot;
      EXPECT_NEAR(v, px.y, 1e-9) << rot;
      EXPECT_NEAR(std::hypot(site.x, site.y), 0.02 * std::hypot(px.x - 100, px.y - 900), 1e-9);  // a rigid turn
    }
  }
}

TEST(PlanAxis, AxisClickGivesTheRotation) {
  const FloorPlan p = plan_0_02();
  EXPECT_DOUBLE_EQ(axis_rotation_from(p, {300, 900}), 0.0);     // right of the origin
  EXPECT_DOUBLE_EQ(axis_rotation_from(p, {100, 700}), 90.0);    // above it
  EXPECT_DOUBLE_EQ(axis_rotation_from(p, {0, 900}), 180.0);     // left
  EXPECT_DOUBLE_EQ(axis_rotation_from(p, {100, 1000}), 270.0);  // below: not -90
  EXPECT_NEAR(axis_rotation_from(p, {200, 800}), 45.0, 1e-12);
  // The clicked pixel is then on the site's +x axis.
  const FloorPlan r = with_rotation(p, axis_rotation_from(p, {180, 840}));
  const Point2 s = r.to_site(180, 840);
  EXPECT_NEAR(s.y, 0.0, 1e-12);
  EXPECT_NEAR(s.x, 0.02 * 100, 1e-12);  // a 60-80-100 triangle
  EXPECT_THROW(axis_rotation_from(p, {100.5, 900.5}), std::invalid_argument);
  EXPECT_THROW(axis_rotation_from(p, {std::nan(""), 0}), std::invalid_argument);
  EXPECT_DOUBLE_EQ(with_rotation(p, -90).rotation_deg, 270.0);
  EXPECT_DOUBLE_EQ(with_rotation(p, 720).rotation_deg, 0.0);
  EXPECT_THROW(with_rotation(p, INFINITY), std::invalid_argument);
}

TEST(PlanAxis, RotatingKeepsEveryPointOnItsPlanPixel) {
  SiteData sd = site_with_every_kind_of_point();
  const SiteData before = sd;
  const auto pixel = [](const FloorPlan& p, const Point2& q) {
    double u = 0, v = 0;
    p.to_pixel(q, u, v);
    return Point2{u, v};
  };
  const auto same_pixel = [&](const Point2& old_pos, const Point2& new_pos) {
    const Point2 a = pixel(before.site.plan, old_pos), b = pixel(sd.site.plan, new_pos);
    EXPECT_NEAR(a.x, b.x, 1e-9);
    EXPECT_NEAR(a.y, b.y, 1e-9);
  };
  reframe_site(sd, with_rotation(sd.site.plan, 90));
  EXPECT_DOUBLE_EQ(sd.site.plan.rotation_deg, 90.0);
  // Known answer: at 90 degrees the old +y (up) is the new +x, the old +x (right) the new -y.
  EXPECT_NEAR(sd.fingerprints[0].position.x, 3.0, 1e-12);
  EXPECT_NEAR(sd.fingerprints[0].position.y, -2.0, 1e-12);
  same_pixel(before.fingerprints[0].position, sd.fingerprints[0].position);
  for (size_t k = 0; k < 4; ++k) same_pixel(before.site.rooms[0].outline[k], sd.site.rooms[0].outline[k]);
  same_pixel(before.site.obstacles[0][2], sd.site.obstacles[0][2]);
  same_pixel(before.walks[0].waypoints[1].position, sd.walks[0].waypoints[1].position);
  same_pixel(before.walks[0].poses[0], sd.walks[0].poses[0]);
  // The grid keeps its lines: the origin that kept its pixel is a whole number of cells away.
  const Point2 kept = reframe_point(before.site.plan, sd.site.plan, before.site.grid_origin);
  const double cell = sd.site.grid_cell_m;
  EXPECT_NEAR(std::remainder(kept.x - sd.site.grid_origin.x, cell), 0.0, 1e-9);
  EXPECT_NEAR(std::remainder(kept.y - sd.site.grid_origin.y, cell), 0.0, 1e-9);
  // And back: everything where it was.
  reframe_site(sd, with_rotation(sd.site.plan, 0));
  EXPECT_NEAR(sd.fingerprints[0].position.x, 2.0, 1e-12);
  EXPECT_NEAR(sd.walks[0].waypoints[1].position.y, 2.0, 1e-12);
}

TEST(DifferenceMap, PairsCellsAndFlagsChangesAboveThreshold) {
  Site site;
  site.grid_cell_m = 0.5;  // the paper's bedroom spacing
  const std::vector<Fingerprint> before = {fp_at(0.25, 0.25, 50), fp_at(0.75, 0.25, 52), fp_at(1.25, 0.25, 48)};
  // The speaker moved next to the second cell; the third cell was not re-measured, a new one was.
  const std::vector<Fingerprint> after = {fp_at(0.26, 0.24, 50.5), fp_at(0.75, 0.25, 61), fp_at(1.75, 0.25, 47)};
  const DifferenceMap d = difference_map(before, after, site, Component::F, 2.0);
  ASSERT_EQ(d.cells.size(), 2u);
  EXPECT_NEAR(d.cells[0].delta, 0.5, 1e-12);
  EXPECT_FALSE(d.cells[0].changed);
  EXPECT_NEAR(d.cells[1].delta, 9.0, 1e-12);
  EXPECT_TRUE(d.cells[1].changed);
  EXPECT_DOUBLE_EQ(d.cells[1].centre.x, 0.75);
  EXPECT_EQ(d.changed_count, 1);
  EXPECT_EQ(d.only_before, 1);
  EXPECT_EQ(d.only_after, 1);
  EXPECT_DOUBLE_EQ(d.max_abs_delta, 9.0);

  RasterParams rp;
  rp.metres_per_pixel = 0.05;
  const Raster r = difference_raster(d, site, rp);
  // The pixel at the centre of the changed cell carries its delta.
  const int col = static_cast<int>((0.75 - r.origin_x) / r.metres_per_pixel);
  const int row = r.height - 1 - static_cast<int>((0.25 - r.origin_y) / r.metres_per_pixel);
  EXPECT_NEAR(r.at(col, row), 9.0, 1e-5);
  EXPECT_THROW(difference_map(before, after, site, Component::F, -1.0), std::invalid_argument);
}

TEST(SiteSummary, CountsCellsAndAreas) {
  SiteData sd;
  sd.site.grid_cell_m = 0.5;
  sd.fingerprints = {fp_at(0.25, 0.25, 1), fp_at(0.3, 0.2, 1), fp_at(0.75, 0.25, 1)};  // two share a cell
  sd.site.rooms.push_back({"Bedroom", {{0, 0}, {3.5, 0}, {3.5, 3.5}, {0, 3.5}}});
  sd.site.obstacles.push_back({{0, 0}, {1, 0}, {1, 0.5}, {0, 0.5}});
  const SiteSummary s = summarize_site(sd);
  EXPECT_EQ(s.fingerprints, 3);
  EXPECT_EQ(s.surveyed_cells, 2);
  EXPECT_DOUBLE_EQ(s.surveyed_area_m2, 0.5);
  EXPECT_DOUBLE_EQ(s.room_area_m2, 12.25);
  EXPECT_DOUBLE_EQ(s.obstacle_area_m2, 0.5);
}

TEST(CellRaster, ObstacleCellsAreExcluded) {
  Site site;
  site.grid_cell_m = 1.0;
  const std::vector<Fingerprint> fps = {fp_at(0.5, 0.5, 40), fp_at(1.5, 0.5, 60)};
  site.obstacles.push_back({{1, 0}, {2, 0}, {2, 1}, {1, 1}});  // a wardrobe over the second cell
  RasterParams rp;
  rp.metres_per_pixel = 0.1;
  const Raster r = cell_raster(fps, site, Component::F, rp);
  auto at = [&](double x, double y) {
    const int col = static_cast<int>((x - r.origin_x) / r.metres_per_pixel);
    const int row = r.height - 1 - static_cast<int>((y - r.origin_y) / r.metres_per_pixel);
    return r.at(col, row);
  };
  EXPECT_FLOAT_EQ(at(0.5, 0.5), 40.0f);
  EXPECT_TRUE(std::isnan(at(1.5, 0.5)));
}
