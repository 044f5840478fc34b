// Survey grid, capture processing, stability check, progress estimate and walk recording.
#include <gtest/gtest.h>

#include <cmath>

#include "fingerprint/db_builder.h"
#include "survey/capture_statistics.h"
#include "survey/survey_grid.h"
#include "survey/walk_recorder.h"

using namespace lodestone;

namespace {

// A 4 m x 3 m room on a 1 m grid with a 1 m x 1 m cabinet in its top-right corner.
SiteData make_room() {
  SiteData sd;
  sd.site.name = "Lab";
  sd.site.rooms = {{"Lab", {{0, 0}, {4, 0}, {4, 3}, {0, 3}}}};
  sd.site.obstacles = {{{3, 2}, {4, 2}, {4, 3}, {3, 3}}};
  sd.site.grid_cell_m = 1.0;
  return sd;
}

RawSample sample(double t, const Vec3& mag) {
  RawSample s;
  s.t = t;
  s.mag = mag;
  s.accel = Vec3(0, 0, 9.81);
  return s;
}

Fingerprint at(double x, double y, double sd_f, double t) {
  Fingerprint fp;
  fp.position = {x, y};
  fp.sample_count = 200;
  fp.mean.fill(45.0);
  fp.stddev.fill(0.4);
  fp.stddev[static_cast<int>(Component::F)] = sd_f;
  fp.timestamp = t;
  return fp;
}

}  // namespace

TEST(SurveyGrid, SnapsToCellsAndSkipsObstacles) {
  const SiteData sd = make_room();
  const CellIndex c = cell_index_of(sd.site, {2.7, 1.2});
  EXPECT_EQ(c, (CellIndex{2, 1}));
  const Point2 centre = cell_centre(sd.site, c);
  EXPECT_DOUBLE_EQ(centre.x, 2.5);
  EXPECT_DOUBLE_EQ(centre.y, 1.5);
  // Negative coordinates floor, not truncate.
  EXPECT_EQ(cell_index_of(sd.site, {-0.2, -1.5}), (CellIndex{-1, -2}));
  const auto cells = reachable_cells(sd);
  EXPECT_EQ(cells.size(), 11u);  // 12 cells, one under the cabinet
  EXPECT_FALSE(is_reachable(sd, {3, 2}));
  EXPECT_TRUE(is_reachable(sd, {0, 0}));
  EXPECT_FALSE(is_reachable(sd, {4, 0}));  // outside the room
  // Row by row from the bottom.
  EXPECT_EQ(cells.front(), (CellIndex{0, 0}));
  EXPECT_EQ(cells[4], (CellIndex{0, 1}));
}

TEST(SurveyGrid, OffsetGridAndSiteWithoutRooms) {
  SiteData sd = make_room();
  sd.site.grid_origin = {0.25, 0.0};
  sd.site.grid_cell_m = 0.5;
  EXPECT_EQ(cell_index_of(sd.site, {0.3, 0.1}), (CellIndex{0, 0}));
  EXPECT_DOUBLE_EQ(cell_centre(sd.site, {0, 0}).x, 0.5);
  SiteData bare;
  bare.site.grid_cell_m = 1.0;
  EXPECT_TRUE(reachable_cells(bare).empty());  // nothing says where the survey is
  bare.fingerprints.push_back(at(0.5, 0.5, 0.3, 0));
  bare.fingerprints.push_back(at(2.5, 0.5, 0.3, 0));
  EXPECT_EQ(reachable_cells(bare).size(), 3u);
  EXPECT_EQ(fingerprint_in_cell(bare, {2, 0}), 1);
  EXPECT_EQ(fingerprint_in_cell(bare, {1, 0}), -1);
}

TEST(Capture, MeanOverCalibratedSamplesKeepsRawSamples) {
  std::vector<RawSample> raw;
  for (int i = 0; i < 200; ++i) raw.push_back(sample(i * 0.1, Vec3(20.0 + (i % 2 ? 0.5 : -0.5), 5.0, -40.0)));
  CalibrationRecord cal;
  cal.sensor_id = "sim:demo";
  cal.offset = Vec3(10.0, -5.0, 2.0);
  const Fingerprint fp = make_capture(raw, &cal, {2.5, 1.5}, "sim:demo", 1.7e9);
  EXPECT_EQ(fp.sample_count, 200);
  ASSERT_EQ(fp.samples.size(), 200u);
  EXPECT_DOUBLE_EQ(fp.samples[0].mag.x(), 19.5);  // raw, not corrected
  EXPECT_NEAR(value(fp.mean, Component::Xs), 10.0, 1e-9);
  EXPECT_NEAR(value(fp.mean, Component::Ys), 10.0, 1e-9);
  EXPECT_NEAR(value(fp.mean, Component::Zs), -42.0, 1e-9);
  EXPECT_NEAR(value(fp.stddev, Component::Xs), 0.5, 1e-9);
  EXPECT_EQ(fp.sensor_id, "sim:demo");
  EXPECT_DOUBLE_EQ(fp.timestamp, 1.7e9);
  const Fingerprint plain = make_capture(raw, nullptr, {2.5, 1.5}, "sim:demo", 1.7e9);
  EXPECT_NEAR(value(plain.mean, Component::Xs), 20.0, 1e-9);
}

TEST(Capture, CalibrationInForceIsTheLatestBeforeTheCapture) {
  Project p;
  CalibrationRecord a, b, other;
  a.sensor_id = b.sensor_id = "s1";
  other.sensor_id = "s2";
  a.date = 100;
  b.date = 200;
  other.date = 150;
  p.calibrations = {b, a, other};
  Fingerprint fp;
  fp.sensor_id = "s1";
  fp.timestamp = 150;
  ASSERT_NE(calibration_in_force(p, fp), nullptr);
  EXPECT_EQ(calibration_in_force(p, fp)->date, 100);
  fp.timestamp = 250;
  EXPECT_EQ(calibration_in_force(p, fp)->date, 200);
  fp.timestamp = 50;
  EXPECT_EQ(calibration_in_force(p, fp), nullptr);
}

TEST(Capture, StabilityFlagsLargeDeviation) {
  StabilityParams params;
  params.max_sd_ut = 1.5;
  EXPECT_TRUE(check_stability(at(0, 0, 0.6, 0), params).stable);
  const StabilityResult bad = check_stability(at(0, 0, 3.2, 0), params);
  EXPECT_FALSE(bad.stable);
  EXPECT_EQ(bad.worst, Component::F);
  EXPECT_DOUBLE_EQ(bad.worst_sd_ut, 3.2);
  Fingerprint empty;
  EXPECT_FALSE(check_stability(empty, params).stable);
}

TEST(Capture, ProgressCountsReachableCellsAndEstimatesTimeLeft) {
  SiteData sd = make_room();
  EXPECT_EQ(survey_progress(sd).total, 11);
  EXPECT_FALSE(survey_progress(sd).seconds_left().has_value());
  sd.fingerprints.push_back(at(0.5, 0.5, 0.4, 1000));
  sd.fingerprints.push_back(at(1.5, 0.5, 0.4, 1030));
  sd.fingerprints.push_back(at(2.5, 0.5, 2.0, 1060));    // unstable
  sd.fingerprints.push_back(at(3.5, 2.5, 0.4, 1090));    // under the cabinet: not counted
  sd.fingerprints.push_back(at(3.5, 0.5, 0.4, 1090 + 3600));  // after a long break
  const SurveyProgress p = survey_progress(sd);
  EXPECT_EQ(p.done, 4);
  EXPECT_EQ(p.warned, 1);
  ASSERT_TRUE(p.seconds_per_cell.has_value());
  EXPECT_DOUBLE_EQ(*p.seconds_per_cell, 30.0);  // the break does not count as pace
  EXPECT_DOUBLE_EQ(*p.seconds_left(), 7 * 30.0);
  // A re-capture that is stable clears the warning of its cell.
  sd.fingerprints.push_back(at(2.6, 0.4, 0.5, 1100));
  EXPECT_EQ(survey_progress(sd).warned, 0);
}

TEST(WalkRecorder, WaypointsTakeTheLatestSampleTime) {
  WalkRecorder rec;
  EXPECT_FALSE(rec.add_waypoint({0, 0}));  // not recording
  rec.start("walk", "sim:demo");
  EXPECT_FALSE(rec.add_waypoint({0, 0}));  // no sample yet
  for (int i = 0; i <= 40; ++i) {
    rec.add_sample(sample(i * 0.1, Vec3(i < 20 ? 30.0 : 50.0, 0, 0)));
    if (i == 0) {
      EXPECT_TRUE(rec.add_waypoint({0.5, 0.5}));
    }
    if (i == 40) {
      EXPECT_TRUE(rec.add_waypoint({2.5, 0.5}));
    }
  }
  rec.add_sample(sample(1.0, Vec3(0, 0, 0)));  // out of order: dropped
  const Walk w = rec.finish();
  EXPECT_FALSE(rec.recording());
  ASSERT_EQ(w.waypoints.size(), 2u);
  EXPECT_EQ(w.samples.size(), 41u);
  EXPECT_DOUBLE_EQ(w.waypoints[1].t, 4.0);
  const auto mid = w.position_at(2.0);
  ASSERT_TRUE(mid.has_value());
  EXPECT_NEAR(mid->x, 1.5, 1e-12);
  EXPECT_TRUE(WalkRecorder::usable(w));
  // Binned on the 1 m grid: cells 0, 1, 2 along y = 0.5.
  Site site = make_room().site;
  const auto fps = bin_walks({&w}, site, BinningParams{});
  ASSERT_EQ(fps.size(), 3u);
  EXPECT_NEAR(value(fps[0].mean, Component::Xs), 30.0, 1e-9);
  EXPECT_NEAR(value(fps[2].mean, Component::Xs), 50.0, 1e-9);
}

TEST(WalkRecorder, ReframeKeepsTheClickedWaypointsOnTheirPlanPixels) {
  FloorPlan from;
  from.metres_per_pixel = 0.02;
  from.origin_u_px = 100;
  from.origin_v_px = 900;
  FloorPlan to = from;
  to.metres_per_pixel = 0.025;  // re-scaled while walking
  to.rotation_deg = 90;         // and the axis turned
  WalkRecorder rec;
  rec.start("walk", "sim:demo");
  rec.add_sample(sample(0.0, Vec3(30, 0, 0)));
  ASSERT_TRUE(rec.add_waypoint({2.0, 3.0}));  // plan pixel (200, 750)
  rec.reframe(from, to);
  double u = 0, v = 0;
  to.to_pixel(rec.walk().waypoints[0].position, u, v);
  EXPECT_NEAR(u, 200.0, 1e-9);
  EXPECT_NEAR(v, 750.0, 1e-9);
  EXPECT_NEAR(rec.walk().waypoints[0].position.x, 150 * 0.025, 1e-12);  // 150 px up is +x now
  EXPECT_NEAR(rec.walk().waypoints[0].position.y, -100 * 0.025, 1e-12);
  EXPECT_DOUBLE_EQ(rec.walk().waypoints[0].t, 0.0);
}

TEST(SurveyGrid, ExtentOfATurnedPlanWithoutRooms) {
  SiteData sd;
  sd.site.plan.width_px = 400;  // 8 m x 6 m at 0.02 m/px, origin at the bottom-left corner
  sd.site.plan.height_px = 300;
  sd.site.plan.metres_per_pixel = 0.02;
  sd.site.plan.origin_v_px = 300;
  const Bounds upright = survey_extent(sd);
  EXPECT_NEAR(upright.width(), 8.0, 1e-12);
  EXPECT_NEAR(upright.height(), 6.0, 1e-12);
  // x up the plan: the plan lies 6 m along x and 8 m along -y, all four corners counted.
  sd.site.plan.rotation_deg = 90;
  const Bounds turned = survey_extent(sd);
  EXPECT_NEAR(turned.min_x, 0.0, 1e-12);
  EXPECT_NEAR(turned.max_x, 6.0, 1e-12);
  EXPECT_NEAR(turned.min_y, -8.0, 1e-12);
  EXPECT_NEAR(turned.max_y, 0.0, 1e-12);
}
