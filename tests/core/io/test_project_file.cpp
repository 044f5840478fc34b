// The *.lodestone project file: full round trip, per-record writes, ids, atomic save, and every
// kind of bad file (missing, garbage, empty, truncated, foreign SQLite, newer schema).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <set>

#include "io/project_file.h"
#include "io_test_util.h"
#include "raw_sqlite.h"

namespace lodestone {
namespace {

namespace fs = std::filesystem;
using test::expect_io_error;
using test::TempDir;
using test::raw_count;
using test::raw_sql;

const double kNaN = std::numeric_limits<double>::quiet_NaN();

RawSample make_sample(double t, bool with_extras) {
  RawSample s;
  s.t = t;
  s.mag = Vec3(20.0 + t, -5.5 * t, -40.25);
  if (with_extras) {
    s.accel = Vec3(0.1, -0.2, 9.81);
    s.gyro = Vec3(0.01, 0.0, -0.03 * t);
    s.orientation = Eigen::Quaterniond(0.9, 0.1, -0.2, 0.3);  // deliberately not normalized
  }
  return s;
}

Fingerprint make_fingerprint(double x, double y, const std::string& room, int n, bool extras) {
  Fingerprint fp;
  fp.position = {x, y};
  fp.room = room;
  for (int i = 0; i < n; ++i) fp.samples.push_back(make_sample(0.02 * i, extras && i % 2 == 0));
  summarize_samples(fp);
  fp.timestamp = 1700000000.5 + x;
  fp.sensor_id = "phone-1";
  fp.note = "note " + room;
  return fp;
}

Project make_project() {
  Project p;
  p.name = "Test project ✓";
  SiteData flat;
  flat.site.name = "Flat";
  flat.site.plan.image_path = "/plans/flat.png";
  flat.site.plan.image = {0x89, 'P', 'N', 'G', 0, 1, 2, 255};
  flat.site.plan.width_px = 800;
  flat.site.plan.height_px = 600;
  flat.site.plan.metres_per_pixel = 0.0125;
  flat.site.plan.origin_u_px = 10.5;
  flat.site.plan.origin_v_px = 590.25;
  flat.site.geo = GeoReference{60.1699, 24.9384, 12.5};
  flat.site.grid_cell_m = 0.5;
  flat.site.grid_origin = {0.25, -0.25};
  flat.site.rooms = {Room{"Kitchen", {{0, 0}, {4, 0}, {4, 3}, {0, 3}}}, Room{"Bedroom", {{4, 0}, {8, 0}, {8, 3.5}}}};
  flat.site.obstacles = {{{1, 1}, {1.5, 1}, {1.5, 2}}};
  flat.fingerprints = {make_fingerprint(1, 1, "Kitchen", 5, true), make_fingerprint(2, 1, "Kitchen", 4, false),
                       make_fingerprint(5, 2, "Bedroom", 0, false)};
  flat.fingerprints[2].sample_count = 17;  // imported: a count without raw samples
  flat.fingerprints[2].mean = {1, 2, 3, 4, 5, kNaN, kNaN};
  flat.fingerprints[2].stddev = {0.1, 0.2, 0.3, 0.4, 0.5, kNaN, kNaN};
  Walk w;
  w.name = "walk 1";
  w.sensor_id = "phone-1";
  for (int i = 0; i < 6; ++i) w.samples.push_back(make_sample(0.1 * i, i % 3 == 0));
  w.waypoints = {Waypoint{0.0, {0, 0}}, Waypoint{0.25, {1, 0.5}}, Waypoint{0.5, {2, 1}}};
  w.poses = {{0, 0}, {0.1, 0}, {0.2, 0.1}, {0.3, 0.1}, {0.4, 0.2}, {0.5, 0.2}};
  w.rooms = {"Kitchen", "Kitchen", "", "Bedroom", "Bedroom", "Kitchen"};
  flat.walks.push_back(w);

  SiteData office;
  office.site.name = "Office";  // no plan, no geo, defaults
  office.fingerprints = {make_fingerprint(10, 20, "", 3, true)};
  Walk bare;
  bare.name = "waypoints only";
  bare.samples = {make_sample(1, false), make_sample(2, false)};
  bare.waypoints = {Waypoint{1, {3, 4}}, Waypoint{2, {5, 6}}};
  office.walks.push_back(bare);

  p.sites = {flat, office};
  CalibrationRecord c;
  c.sensor_id = "phone-1";
  c.model = "hard+soft";
  c.offset = Vec3(12.5, -3.25, 40);
  c.matrix = {1.01, 0.02, 0, 0.02, 0.99, 0.001, 0, 0.001, 1.0};
  c.field_strength_ut = 49.8;
  c.fit_error_pct = 1.7;
  c.date = 1700000123.0;
  c.sample_count = 512;
  p.calibrations.push_back(c);
  return p;
}

void expect_same(double a, double b, const std::string& what) {
  if (std::isnan(a)) {
    EXPECT_TRUE(std::isnan(b)) << what;
  } else {
    EXPECT_EQ(a, b) << what;
  }
}

void expect_same_vec(const std::optional<Vec3>& a, const std::optional<Vec3>& b) {
  ASSERT_EQ(a.has_value(), b.has_value());
  if (a) {
    EXPECT_EQ(*a, *b);
  }
}

void expect_same_samples(const std::vector<RawSample>& a, const std::vector<RawSample>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].t, b[i].t);
    EXPECT_EQ(a[i].mag, b[i].mag);
    expect_same_vec(a[i].accel, b[i].accel);
    expect_same_vec(a[i].gyro, b[i].gyro);
    ASSERT_EQ(a[i].orientation.has_value(), b[i].orientation.has_value());
    if (a[i].orientation) {
      EXPECT_EQ(a[i].orientation->coeffs(), b[i].orientation->coeffs());
    }
  }
}

void expect_same_fingerprint(const Fingerprint& a, const Fingerprint& b) {
  EXPECT_EQ(a.position, b.position);
  EXPECT_EQ(a.room, b.room);
  for (std::size_t k = 0; k < 7; ++k) {
    expect_same(a.mean[k], b.mean[k], "mean " + std::to_string(k));
    expect_same(a.stddev[k], b.stddev[k], "sd " + std::to_string(k));
  }
  EXPECT_EQ(a.sample_count, b.sample_count);
  EXPECT_EQ(a.timestamp, b.timestamp);
  EXPECT_EQ(a.sensor_id, b.sensor_id);
  EXPECT_EQ(a.note, b.note);
  expect_same_samples(a.samples, b.samples);
}

void expect_same_project(const Project& a, const Project& b) {
  EXPECT_EQ(a.name, b.name);
  ASSERT_EQ(a.sites.size(), b.sites.size());
  for (std::size_t s = 0; s < a.sites.size(); ++s) {
    const Site& sa = a.sites[s].site;
    const Site& sb = b.sites[s].site;
    EXPECT_EQ(sa.name, sb.name);
    EXPECT_EQ(sa.plan.image_path, sb.plan.image_path);
    EXPECT_EQ(sa.plan.image, sb.plan.image);
    EXPECT_EQ(sa.plan.width_px, sb.plan.width_px);
    EXPECT_EQ(sa.plan.height_px, sb.plan.height_px);
    EXPECT_EQ(sa.plan.metres_per_pixel, sb.plan.metres_per_pixel);
    EXPECT_EQ(sa.plan.origin_u_px, sb.plan.origin_u_px);
    EXPECT_EQ(sa.plan.origin_v_px, sb.plan.origin_v_px);
    ASSERT_EQ(sa.geo.has_value(), sb.geo.has_value());
    if (sa.geo) {
      EXPECT_EQ(sa.geo->origin_lat_deg, sb.geo->origin_lat_deg);
      EXPECT_EQ(sa.geo->origin_lon_deg, sb.geo->origin_lon_deg);
      EXPECT_EQ(sa.geo->rotation_deg, sb.geo->rotation_deg);
    }
    EXPECT_EQ(sa.grid_cell_m, sb.grid_cell_m);
    EXPECT_EQ(sa.grid_origin, sb.grid_origin);
    ASSERT_EQ(sa.rooms.size(), sb.rooms.size());
    for (std::size_t r = 0; r < sa.rooms.size(); ++r) {
      EXPECT_EQ(sa.rooms[r].name, sb.rooms[r].name);
      EXPECT_EQ(sa.rooms[r].outline, sb.rooms[r].outline);
    }
    EXPECT_EQ(sa.obstacles, sb.obstacles);
    const auto& fa = a.sites[s].fingerprints;
    const auto& fb = b.sites[s].fingerprints;
    ASSERT_EQ(fa.size(), fb.size());
    for (std::size_t i = 0; i < fa.size(); ++i) expect_same_fingerprint(fa[i], fb[i]);
    const auto& wa = a.sites[s].walks;
    const auto& wb = b.sites[s].walks;
    ASSERT_EQ(wa.size(), wb.size());
    for (std::size_t i = 0; i < wa.size(); ++i) {
      EXPECT_EQ(wa[i].name, wb[i].name);
      EXPECT_EQ(wa[i].sensor_id, wb[i].sensor_id);
      expect_same_samples(wa[i].samples, wb[i].samples);
      ASSERT_EQ(wa[i].waypoints.size(), wb[i].waypoints.size());
      for (std::size_t k = 0; k < wa[i].waypoints.size(); ++k) {
        EXPECT_EQ(wa[i].waypoints[k].t, wb[i].waypoints[k].t);
        EXPECT_EQ(wa[i].waypoints[k].position, wb[i].waypoints[k].position);
      }
      EXPECT_EQ(wa[i].poses, wb[i].poses);
      EXPECT_EQ(wa[i].rooms, wb[i].rooms);
    }
  }
  ASSERT_EQ(a.calibrations.size(), b.calibrations.size());
  for (std::size_t i = 0; i < a.calibrations.size(); ++i) {
    const CalibrationRecord& ca = a.calibrations[i];
    const CalibrationRecord& cb = b.calibrations[i];
    EXPECT_EQ(ca.sensor_id, cb.sensor_id);
    EXPECT_EQ(ca.model, cb.model);
    EXPECT_EQ(ca.offset, cb.offset);
    EXPECT_EQ(ca.matrix, cb.matrix);
    EXPECT_EQ(ca.field_strength_ut, cb.field_strength_ut);
    EXPECT_EQ(ca.fit_error_pct, cb.fit_error_pct);
    EXPECT_EQ(ca.date, cb.date);
    EXPECT_EQ(ca.sample_count, cb.sample_count);
  }
}

TEST(ProjectFile, RoundTripsEveryField) {
  TempDir dir;
  const Project p = make_project();
  ASSERT_TRUE(std::isnan(p.sites[0].fingerprints[1].mean[5]));  // no gravity: V is NaN
  const fs::path file = dir / "p.lodestone";
  {
    ProjectFile f = ProjectFile::create(file);
    f.save(p);
  }
  const Project back = ProjectFile::open(file).load();
  expect_same_project(p, back);
  // Ids were assigned, distinct, and positive.
  EXPECT_GT(back.sites[0].fingerprints[0].id, 0);
  EXPECT_NE(back.sites[0].fingerprints[0].id, back.sites[0].fingerprints[1].id);
  EXPECT_GT(back.sites[0].walks[0].id, 0);
  EXPECT_GT(back.calibrations[0].id, 0);
}

TEST(ProjectFile, SaveKeepsIdsAndReplacesContent) {
  TempDir dir;
  const fs::path file = dir / "p.lodestone";
  ProjectFile f = ProjectFile::create(file);
  f.save(make_project());
  Project loaded = f.load();
  const std::int64_t kept = loaded.sites[0].fingerprints[1].id;
  // Drop a site and reorder: ids of the survivors stay, content is replaced (not appended).
  loaded.sites.pop_back();
  std::swap(loaded.sites[0].fingerprints[0], loaded.sites[0].fingerprints[1]);
  loaded.sites[0].fingerprints.push_back(make_fingerprint(7, 7, "", 2, false));  // id 0: new
  f.save(loaded);
  const Project again = f.load();
  ASSERT_EQ(again.sites.size(), 1u);
  ASSERT_EQ(again.sites[0].fingerprints.size(), 4u);
  EXPECT_EQ(again.sites[0].fingerprints[0].id, kept);
  EXPECT_EQ(again.sites[0].fingerprints[0].position, (Point2{2, 1}));
  EXPECT_GT(again.sites[0].fingerprints[3].id, 0);
  std::set<std::int64_t> ids;
  for (const auto& fp : again.sites[0].fingerprints) ids.insert(fp.id);
  EXPECT_EQ(ids.size(), 4u);
}

TEST(ProjectFile, AddFingerprintThenReopen) {
  TempDir dir;
  const fs::path file = dir / "p.lodestone";
  std::int64_t id1 = 0, id2 = 0;
  {
    ProjectFile f = ProjectFile::create(file);
    Site site;
    site.name = "Lab";
    site.rooms = {Room{"R1", {{0, 0}, {1, 0}, {1, 1}}}};
    f.add_site(site);
    Fingerprint a = make_fingerprint(0.5, 0.5, "R1", 8, true);
    id1 = f.add_fingerprint("Lab", a);
    EXPECT_EQ(a.id, id1);
    Fingerprint b = make_fingerprint(1.5, 0.5, "", 3, false);
    id2 = f.add_fingerprint("Lab", b);
    EXPECT_GT(id2, id1);
    Fingerprint orphan = make_fingerprint(0, 0, "", 1, false);
    expect_io_error([&] { f.add_fingerprint("Nowhere", orphan); }, IoError::Kind::Write, "no site named 'Nowhere'");
    EXPECT_EQ(orphan.id, 0);
    Walk w;
    w.name = "w";
    w.samples = {make_sample(0, true), make_sample(1, false)};
    EXPECT_GT(f.add_walk("Lab", w), 0);
    CalibrationRecord c;
    c.sensor_id = "s";
    f.save_calibration(c);
    EXPECT_GT(c.id, 0);
    c.fit_error_pct = 2.5;
    const std::int64_t cal_id = c.id;
    f.save_calibration(c);  // replace, same id
    EXPECT_EQ(c.id, cal_id);
  }
  const Project p = load_project(file);
  ASSERT_EQ(p.sites.size(), 1u);
  EXPECT_EQ(p.sites[0].site.rooms.size(), 1u);
  ASSERT_EQ(p.sites[0].fingerprints.size(), 2u);
  EXPECT_EQ(p.sites[0].fingerprints[0].id, id1);
  EXPECT_EQ(p.sites[0].fingerprints[0].samples.size(), 8u);
  expect_same_fingerprint(make_fingerprint(0.5, 0.5, "R1", 8, true), p.sites[0].fingerprints[0]);
  EXPECT_EQ(p.sites[0].fingerprints[1].id, id2);
  ASSERT_EQ(p.sites[0].walks.size(), 1u);
  EXPECT_TRUE(p.sites[0].walks[0].samples[0].orientation.has_value());
  ASSERT_EQ(p.calibrations.size(), 1u);
  EXPECT_EQ(p.calibrations[0].fit_error_pct, 2.5);
}

TEST(ProjectFile, UpdateAndDeleteFingerprint) {
  TempDir dir;
  ProjectFile f = ProjectFile::create(dir / "p.lodestone");
  Site site;
  site.name = "Lab";
  f.add_site(site);
  Fingerprint a = make_fingerprint(1, 1, "", 4, false);
  Fingerprint b = make_fingerprint(2, 2, "", 4, false);
  f.add_fingerprint("Lab", a);
  f.add_fingerprint("Lab", b);
  a.room = "Moved";
  a.samples.resize(2);
  summarize_samples(a);
  f.update_fingerprint(a);
  f.delete_fingerprint(b.id);
  const Project p = f.load();
  ASSERT_EQ(p.sites[0].fingerprints.size(), 1u);
  expect_same_fingerprint(a, p.sites[0].fingerprints[0]);
  expect_io_error([&] { f.delete_fingerprint(b.id); }, IoError::Kind::Write, "no fingerprint");
  Fingerprint ghost = b;
  expect_io_error([&] { f.update_fingerprint(ghost); }, IoError::Kind::Write, "no fingerprint");
  // A new fingerprint never reuses the deleted id.
  Fingerprint c = make_fingerprint(3, 3, "", 1, false);
  f.add_fingerprint("Lab", c);
  EXPECT_GT(c.id, b.id);
}

TEST(ProjectFile, UpdateAndDeleteSite) {
  TempDir dir;
  ProjectFile f = ProjectFile::create(dir / "p.lodestone");
  f.save(make_project());
  Site flat = f.load().sites[0].site;
  flat.rooms.pop_back();
  flat.geo.reset();
  f.update_site(flat);
  f.delete_site("Office");
  const Project p = f.load();
  ASSERT_EQ(p.sites.size(), 1u);
  EXPECT_EQ(p.sites[0].site.rooms.size(), 1u);
  EXPECT_FALSE(p.sites[0].site.geo.has_value());
  EXPECT_EQ(p.sites[0].fingerprints.size(), 3u);  // its data is kept
  // The cascade removed the deleted site's rows everywhere.
  const fs::path file = f.path();
  EXPECT_EQ(raw_count(file, "SELECT COUNT(*) FROM fingerprints"), 3);
  EXPECT_EQ(raw_count(file, "SELECT COUNT(*) FROM fingerprint_samples"), 2);  // third has no samples
  EXPECT_EQ(raw_count(file, "SELECT COUNT(*) FROM walks"), 1);
  EXPECT_EQ(raw_count(file, "SELECT COUNT(*) FROM waypoints"), 3);
  Site dup;
  dup.name = "Flat";
  expect_io_error([&] { f.add_site(dup); }, IoError::Kind::Write, "already a site named 'Flat'");
}

TEST(ProjectFile, FailedWriteLeavesFileUnchanged) {
  TempDir dir;
  ProjectFile f = ProjectFile::create(dir / "p.lodestone");
  f.save(make_project());
  Project bad = make_project();
  bad.sites[1].walks[0].poses = {{1, 1}};  // 1 pose for 2 samples: rejected mid-transaction
  expect_io_error([&] { f.save(bad); }, IoError::Kind::Write, "1 poses for 2 samples");
  expect_same_project(make_project(), f.load());
  Project twins = make_project();
  twins.sites[1].site.name = "Flat";
  expect_io_error([&] { f.save(twins); }, IoError::Kind::Write, "two sites are named 'Flat'");
}

TEST(ProjectFile, CreateRefusesExistingFileUnlessOverwrite) {
  TempDir dir;
  const fs::path file = dir / "p.lodestone";
  test::write_file(file, "keep me");
  expect_io_error([&] { ProjectFile::create(file); }, IoError::Kind::Write, "already exists");
  EXPECT_EQ(test::read_file(file), "keep me");
  ProjectFile f = ProjectFile::create(file, ProjectFile::CreateMode::Overwrite);
  EXPECT_TRUE(f.load().sites.empty());
}

TEST(ProjectFile, MoveOnly) {
  static_assert(!std::is_copy_constructible_v<ProjectFile>);
  static_assert(std::is_nothrow_move_constructible_v<ProjectFile>);
  TempDir dir;
  ProjectFile a = ProjectFile::create(dir / "p.lodestone");
  ProjectFile b = std::move(a);
  b.set_project_name("moved");
  EXPECT_EQ(b.load().name, "moved");
}

TEST(ProjectFile, SaveProjectWritesAtomically) {
  TempDir dir;
  const fs::path file = dir / "p.lodestone";
  save_project(make_project(), file);
  expect_same_project(make_project(), load_project(file));
  // Saving over an existing project replaces it and leaves no temp or journal files behind.
  Project smaller = make_project();
  smaller.sites.pop_back();
  save_project(smaller, file);
  EXPECT_EQ(load_project(file).sites.size(), 1u);
  std::size_t files = 0;
  for (const auto& e : fs::directory_iterator(dir.path())) {
    ++files;
    EXPECT_EQ(e.path().filename(), "p.lodestone");
  }
  EXPECT_EQ(files, 1u);
  // A failing save (invalid project) keeps the old file intact.
  Project bad = make_project();
  bad.sites[0].walks[0].rooms = {"only one"};
  expect_io_error([&] { save_project(bad, file); }, IoError::Kind::Write, "room labels");
  EXPECT_EQ(load_project(file).sites.size(), 1u);
  files = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir.path())) ++files;
  EXPECT_EQ(files, 1u);
}

TEST(ProjectFile, SaveIntoMissingFolderNamesTheTarget) {
  TempDir dir;
  expect_io_error([&] { save_project(make_project(), dir / "no" / "p.lodestone"); }, IoError::Kind::Write,
                  "p.lodestone: cannot save, the folder");
}

// ---- bad files ----

TEST(ProjectFileErrors, MissingFile) {
  TempDir dir;
  expect_io_error([&] { ProjectFile::open(dir / "absent.lodestone"); }, IoError::Kind::NotFound, "absent.lodestone");
  expect_io_error([&] { ProjectFile::open(dir.path()); }, IoError::Kind::NotFound);
}

TEST(ProjectFileErrors, GarbageFile) {
  TempDir dir;
  const fs::path file = dir / "garbage.lodestone";
  std::string bytes;
  for (int i = 0; i < 5000; ++i) bytes += static_cast<char>((i * 7919) % 251);
  test::write_file(file, bytes);
  expect_io_error([&] { ProjectFile::open(file); }, IoError::Kind::NotLodestone, "garbage.lodestone");
  test::write_file(file, "hello");  // shorter than the SQLite header
  expect_io_error([&] { ProjectFile::open(file); }, IoError::Kind::NotLodestone, "not an SQLite database");
}

TEST(ProjectFileErrors, EmptyFile) {
  TempDir dir;
  const fs::path file = dir / "empty.lodestone";
  test::write_file(file, "");
  expect_io_error([&] { ProjectFile::open(file); }, IoError::Kind::Corrupt, "empty");
  EXPECT_EQ(fs::file_size(file), 0u);  // opening did not turn it into a database
}

TEST(ProjectFileErrors, TruncatedFile) {
  TempDir dir;
  const fs::path file = dir / "cut.lodestone";
  Project big = make_project();
  for (int i = 0; i < 40; ++i) big.sites[0].fingerprints.push_back(make_fingerprint(i, 0, "", 60, true));
  save_project(big, file);
  const std::string full = test::read_file(file);
  ASSERT_GT(full.size(), 8192u);
  test::write_file(file, full.substr(0, full.size() / 2));
  expect_io_error([&] { ProjectFile::open(file).load(); }, IoError::Kind::Corrupt, "cut off");
  // Cut inside the 100-byte header, too.
  test::write_file(file, full.substr(0, 60));
  expect_io_error([&] { ProjectFile::open(file); }, IoError::Kind::Corrupt, "cut.lodestone");
}

TEST(ProjectFileErrors, PlainSqliteWithoutMeta) {
  TempDir dir;
  const fs::path file = dir / "other.db";
  raw_sql(file, "CREATE TABLE contacts(name TEXT); INSERT INTO contacts VALUES ('x');");
  expect_io_error([&] { ProjectFile::open(file); }, IoError::Kind::NotLodestone, "not a Lodestone project");
}

TEST(ProjectFileErrors, SqliteWithForeignMeta) {
  TempDir dir;
  const fs::path file = dir / "other.db";
  raw_sql(file, "CREATE TABLE meta(key TEXT PRIMARY KEY, value TEXT); INSERT INTO meta VALUES ('application', 'notes');");
  expect_io_error([&] { ProjectFile::open(file); }, IoError::Kind::NotLodestone, "notes");
}

TEST(ProjectFileErrors, SqliteWithOtherMetaLayout) {
  TempDir dir;
  const fs::path file = dir / "other.db";
  raw_sql(file, "CREATE TABLE meta(id INTEGER, blob BLOB);");
  expect_io_error([&] { ProjectFile::open(file); }, IoError::Kind::NotLodestone, "unexpected meta table");
}

TEST(ProjectFileErrors, DamagedContent) {
  TempDir dir;
  const fs::path file = dir / "damaged.lodestone";
  save_project(make_project(), file);
  std::string bytes = test::read_file(file);
  // Keep the 100-byte header, scribble over the rest of page 1 (the schema table's root page).
  for (std::size_t i = 100; i < 4096 && i < bytes.size(); ++i) bytes[i] = static_cast<char>(0xA5 ^ (i * 31));
  test::write_file(file, bytes);
  expect_io_error([&] { ProjectFile::open(file).load(); }, IoError::Kind::Corrupt, "damaged.lodestone");
}

TEST(ProjectFileErrors, NewerSchemaVersion) {
  TempDir dir;
  const fs::path file = dir / "future.lodestone";
  save_project(make_project(), file);
  raw_sql(file, "UPDATE meta SET value = '7' WHERE key IN ('schema_version', 'min_reader_version');");
  const std::string msg = expect_io_error([&] { ProjectFile::open(file); }, IoError::Kind::NewerVersion, "newer Lodestone");
  EXPECT_NE(msg.find("schema 7"), std::string::npos) << msg;
  EXPECT_NE(msg.find("future.lodestone"), std::string::npos) << msg;
  // A newer file that declares itself readable by schema 1 still opens.
  raw_sql(file, "UPDATE meta SET value = '1' WHERE key = 'min_reader_version';");
  EXPECT_EQ(load_project(file).sites.size(), 2u);
}

TEST(ProjectFileErrors, DamagedSampleBlob) {
  TempDir dir;
  const fs::path file = dir / "blob.lodestone";
  save_project(make_project(), file);
  raw_sql(file, "UPDATE walks SET samples = x'4C53533102000000' WHERE name = 'walk 1';");  // count 2, no data
  expect_io_error([&] { load_project(file); }, IoError::Kind::Corrupt, "walk 'walk 1'");
}

}  // namespace
}  // namespace lodestone
