// The project file's plan frame: the axis rotation column (schema 2) round trip, the upgrade of a
// schema-1 file, min_reader_version following the content (older builds keep reading files without
// a rotated plan), and replace_site_frame: every position of a re-framed site in one transaction,
// so a failure half-way (injected by an SQLite trigger) leaves the old frame entirely.
#include <gtest/gtest.h>

#include "io/project_file.h"
#include "io_test_util.h"
#include "raw_sqlite.h"
#include "survey/plan_scale.h"

namespace lodestone {
namespace {

namespace fs = std::filesystem;
using test::expect_io_error;
using test::TempDir;
using test::raw_sql;
using test::raw_text;

std::string meta(const fs::path& file, const std::string& key) {
  return raw_text(file, "SELECT value FROM meta WHERE key = '" + key + "'");
}

Fingerprint fingerprint_at(double x, double y) {
  Fingerprint fp;
  fp.position = {x, y};
  for (int i = 0; i < 3; ++i) {
    RawSample s;
    s.t = 0.01 * i;
    s.mag = Vec3(20 + x, -5 + y, -40 + i);
    fp.samples.push_back(s);
  }
  summarize_samples(fp);
  return fp;
}

Walk walk_through(const std::string& name, std::vector<Waypoint> waypoints) {
  Walk w;
  w.name = name;
  for (int i = 0; i < 4; ++i) {
    RawSample s;
    s.t = 0.5 * i;
    s.mag = Vec3(i, 2 * i, 3 * i);
    w.samples.push_back(s);
  }
  w.waypoints = std::move(waypoints);
  w.poses = {{0, 0}, {0.5, 0.25}, {1, 0.5}, {1.5, 0.75}};
  return w;
}

// A scaled floor with fingerprints, a room, an obstacle and two recorded walks.
Project floor_project() {
  Project p;
  p.name = "Frames";
  SiteData sd;
  sd.site.name = "Ground floor";
  sd.site.plan.width_px = 1000;
  sd.site.plan.height_px = 800;
  sd.site.plan.metres_per_pixel = 0.02;
  sd.site.plan.origin_u_px = 100;
  sd.site.plan.origin_v_px = 700;
  sd.site.rooms = {Room{"Hall", {{0, 0}, {6, 0}, {6, 4}, {0, 4}}}};
  sd.site.obstacles = {{{1, 1}, {2, 1}, {2, 2}}};
  sd.site.grid_origin = {0.5, 0.5};
  for (int k = 0; k < 5; ++k) sd.fingerprints.push_back(fingerprint_at(0.5 + k, 1.5));
  sd.walks.push_back(walk_through("first", {{0.0, {0.5, 0.5}}, {1.5, {3.0, 2.0}}}));
  sd.walks.push_back(walk_through("second", {{0.0, {5.0, 3.0}}, {1.0, {1.0, 3.0}}, {1.5, {1.0, 1.0}}}));
  SiteData other;
  other.site.name = "Cellar";
  p.sites = {sd, other};
  return p;
}

void expect_near(const Point2& a, const Point2& b, const char* what) {
  EXPECT_NEAR(a.x, b.x, 1e-12) << what;
  EXPECT_NEAR(a.y, b.y, 1e-12) << what;
}

void expect_frame(const SiteData& got, const SiteData& want) {
  EXPECT_EQ(got.site.plan.metres_per_pixel, want.site.plan.metres_per_pixel);
  EXPECT_EQ(got.site.plan.rotation_deg, want.site.plan.rotation_deg);
  EXPECT_EQ(got.site.plan.origin_u_px, want.site.plan.origin_u_px);
  expect_near(got.site.grid_origin, want.site.grid_origin, "grid origin");
  ASSERT_EQ(got.fingerprints.size(), want.fingerprints.size());
  for (size_t k = 0; k < got.fingerprints.size(); ++k) {
    expect_near(got.fingerprints[k].position, want.fingerprints[k].position, "fingerprint");
    EXPECT_EQ(got.fingerprints[k].samples.size(), want.fingerprints[k].samples.size());
    EXPECT_EQ(got.fingerprints[k].mean[static_cast<int>(Component::F)],
              want.fingerprints[k].mean[static_cast<int>(Component::F)]);
  }
  expect_near(got.site.rooms[0].outline[2], want.site.rooms[0].outline[2], "room");
  expect_near(got.site.obstacles[0][1], want.site.obstacles[0][1], "obstacle");
  ASSERT_EQ(got.walks.size(), want.walks.size());
  for (size_t k = 0; k < got.walks.size(); ++k) {
    ASSERT_EQ(got.walks[k].waypoints.size(), want.walks[k].waypoints.size());
    for (size_t i = 0; i < got.walks[k].waypoints.size(); ++i) {
      expect_near(got.walks[k].waypoints[i].position, want.walks[k].waypoints[i].position, "waypoint");
      EXPECT_EQ(got.walks[k].waypoints[i].t, want.walks[k].waypoints[i].t);
    }
    ASSERT_EQ(got.walks[k].poses.size(), want.walks[k].poses.size());
    for (size_t i = 0; i < got.walks[k].poses.size(); ++i)
      expect_near(got.walks[k].poses[i], want.walks[k].poses[i], "pose");
    EXPECT_EQ(got.walks[k].samples.size(), want.walks[k].samples.size());
  }
}

TEST(ProjectFrame, RotationIsStoredAndOlderReadersFollowTheContent) {
  TempDir dir;
  const fs::path file = dir / "rotated.lodestone";
  save_project(floor_project(), file);
  EXPECT_EQ(meta(file, "schema_version"), "2");
  EXPECT_EQ(meta(file, "min_reader_version"), "1");  // nothing rotated: a schema-1 build reads it
  {
    ProjectFile pf = ProjectFile::open(file);
    Site s = pf.load().sites[0].site;
    s.plan.rotation_deg = 33.5;
    pf.update_site(s);
    EXPECT_EQ(pf.load().sites[0].site.plan.rotation_deg, 33.5);
  }
  EXPECT_EQ(meta(file, "min_reader_version"), "2");  // a schema-1 build would ignore the rotation
  EXPECT_EQ(load_project(file).sites[0].site.plan.rotation_deg, 33.5);
  {
    ProjectFile pf = ProjectFile::open(file);
    Site s = pf.load().sites[0].site;
    s.plan.rotation_deg = 0;
    pf.update_site(s);
  }
  EXPECT_EQ(meta(file, "min_reader_version"), "1");
  // Deleting the only rotated site lowers it too; a newer schema's own higher value is kept.
  {
    Project p = floor_project();
    p.sites[1].site.plan.rotation_deg = 90;
    save_project(p, file);
  }
  EXPECT_EQ(meta(file, "min_reader_version"), "2");
  ProjectFile::open(file).delete_site("Cellar");
  EXPECT_EQ(meta(file, "min_reader_version"), "1");
  raw_sql(file, "UPDATE meta SET value = '3' WHERE key = 'schema_version';");
  raw_sql(file, "UPDATE meta SET value = '2' WHERE key = 'min_reader_version';");
  ProjectFile::open(file).update_site(load_project(file).sites[0].site);
  EXPECT_EQ(meta(file, "min_reader_version"), "2");
}

TEST(ProjectFrame, SchemaOneFileIsUpgradedWithRotationZero) {
  TempDir dir;
  const fs::path file = dir / "old.lodestone";
  save_project(floor_project(), file);
  // What a schema-1 build wrote: no rotation column, version 1 throughout.
  raw_sql(file, "ALTER TABLE sites DROP COLUMN plan_rotation_deg; "
                "UPDATE meta SET value = '1' WHERE key IN ('schema_version', 'min_reader_version');");
  ASSERT_EQ(raw_text(file, "SELECT COUNT(*) FROM pragma_table_info('sites') WHERE name = 'plan_rotation_deg'"), "0");
  const Project p = load_project(file);
  ASSERT_EQ(p.sites.size(), 2u);
  EXPECT_EQ(p.sites[0].site.plan.rotation_deg, 0.0);
  EXPECT_EQ(p.sites[0].site.plan.metres_per_pixel, 0.02);
  EXPECT_EQ(p.sites[0].fingerprints.size(), 5u);
  EXPECT_EQ(p.sites[0].walks[1].waypoints.size(), 3u);
  EXPECT_EQ(raw_text(file, "SELECT COUNT(*) FROM pragma_table_info('sites') WHERE name = 'plan_rotation_deg'"), "1");
  EXPECT_EQ(meta(file, "schema_version"), "2");
  EXPECT_EQ(meta(file, "min_reader_version"), "1");  // still readable by the build that wrote it
  // And it takes a rotation like a new file.
  {
    ProjectFile pf = ProjectFile::open(file);
    Site s = p.sites[0].site;
    s.plan.rotation_deg = 270;
    pf.update_site(s);
  }
  EXPECT_EQ(load_project(file).sites[0].site.plan.rotation_deg, 270.0);
}

TEST(ProjectFrame, ReplaceSiteFrameMovesFingerprintsWalksAndShapes) {
  TempDir dir;
  const fs::path file = dir / "frame.lodestone";
  save_project(floor_project(), file);
  ProjectFile pf = ProjectFile::open(file);
  const SiteData before = pf.load().sites[0];
  SiteData moved = before;
  reframe_site(moved, with_rotation(with_scale(before.site.plan, 0.025), 90));
  pf.replace_site_frame(moved);
  const Project after = pf.load();
  expect_frame(after.sites[0], moved);
  // Every waypoint stayed on its plan pixel (the reason for moving them at all).
  double u0 = 0, v0 = 0, u1 = 0, v1 = 0;
  before.site.plan.to_pixel(before.walks[1].waypoints[2].position, u0, v0);
  after.sites[0].site.plan.to_pixel(after.sites[0].walks[1].waypoints[2].position, u1, v1);
  EXPECT_NEAR(u0, u1, 1e-9);
  EXPECT_NEAR(v0, v1, 1e-9);
  // The other floor is untouched, and raw samples survived the in-place update.
  EXPECT_EQ(after.sites[1].site.name, "Cellar");
  EXPECT_EQ(after.sites[0].fingerprints[3].samples[2].mag, before.fingerprints[3].samples[2].mag);
  EXPECT_EQ(after.sites[0].walks[0].samples[3].mag, before.walks[0].samples[3].mag);
}

TEST(ProjectFrame, AFailureHalfWayLeavesTheOldFrame) {
  TempDir dir;
  const fs::path file = dir / "atomic.lodestone";
  save_project(floor_project(), file);
  const SiteData before = load_project(file).sites[0];
  // The site row, every fingerprint and the first walk are written before the second walk's
  // waypoints, where this trigger makes SQLite fail (as a full disk or a crash would).
  raw_sql(file, "CREATE TRIGGER inject_failure BEFORE INSERT ON waypoints WHEN NEW.walk_id = " +
                    std::to_string(before.walks[1].id) + " BEGIN SELECT RAISE(ABORT, 'injected failure'); END;");
  SiteData moved = before;
  reframe_site(moved, with_origin(with_scale(before.site.plan, 0.04), {300, 500}));
  {
    ProjectFile pf = ProjectFile::open(file);
    expect_io_error([&] { pf.replace_site_frame(moved); }, IoError::Kind::Write, "injected failure");
    expect_frame(pf.load().sites[0], before);
  }
  expect_frame(load_project(file).sites[0], before);  // and after closing: nothing of it was committed

  // An id the file does not have (a stale model) is refused the same way, after the other rows.
  raw_sql(file, "DROP TRIGGER inject_failure;");
  ProjectFile pf = ProjectFile::open(file);
  SiteData stale = moved;
  stale.fingerprints.back().id = 987654;
  expect_io_error([&] { pf.replace_site_frame(stale); }, IoError::Kind::Write, "no fingerprint with id 987654");
  stale = moved;
  stale.walks.back().id = 0;
  expect_io_error([&] { pf.replace_site_frame(stale); }, IoError::Kind::Write, "no walk");
  stale = moved;
  stale.site.name = "Attic";
  expect_io_error([&] { pf.replace_site_frame(stale); }, IoError::Kind::Write, "no site named 'Attic'");
  expect_frame(pf.load().sites[0], before);
  pf.replace_site_frame(moved);
  expect_frame(pf.load().sites[0], moved);
}

}  // namespace
}  // namespace lodestone
