// Indoor Location Competition import against the real site2/F8 developers' set: counts from its
// README, exact first values, plan scale, and magnetometer interpolated at waypoints vs the
// reference waypoint_magnetometer.csv.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <iostream>
#include <cmath>
#include <map>

#include "io/csv_reader.h"
#include "io/ilc_import.h"
#include "io/project_file.h"
#include "io/png_info.h"
#include "io_test_util.h"

namespace lodestone {
namespace {

using test::expect_io_error;

const std::filesystem::path kFloor = test::dataset("ilc20-site2-F8");

TEST(IlcImport, ReadsOnePathFileExactly) {
  IlcPathInfo info;
  const Walk w = read_ilc_path(kFloor / "path_data_files" / "5dd4da9cd48f840006f144e0.txt", &info);
  EXPECT_EQ(w.name, "5dd4da9cd48f840006f144e0");
  EXPECT_EQ(w.sensor_id, "OPPO PBCM10");
  EXPECT_EQ(info.site_name, "杭州大悦城");
  EXPECT_EQ(info.floor_name, "F8");
  EXPECT_EQ(info.site_id, "5dbc1d84c1eb61796cf7c010");
  ASSERT_EQ(w.waypoints.size(), 8u);
  ASSERT_EQ(w.samples.size(), 1568u);
  // 1574229541472	TYPE_WAYPOINT	66.59882	168.4582
  EXPECT_DOUBLE_EQ(w.waypoints[0].t, 1574229541.472);
  EXPECT_EQ(w.waypoints[0].position, (Point2{66.59882, 168.4582}));
  // 1574229541602	TYPE_MAGNETIC_FIELD	-26.135254	-24.398804	-23.500061	3
  EXPECT_DOUBLE_EQ(w.samples[0].t, 1574229541.602);
  EXPECT_EQ(w.samples[0].mag, Vec3(-26.135254, -24.398804, -23.500061));
  EXPECT_FALSE(w.samples[0].accel.has_value());  // this file has no accelerometer stream
  EXPECT_TRUE(std::is_sorted(w.waypoints.begin(), w.waypoints.end(),
                             [](const Waypoint& a, const Waypoint& b) { return a.t < b.t; }));
}

TEST(IlcImport, AttachesImuToSamplesInTheLongWalk) {
  IlcPathInfo info;
  const Walk w = read_ilc_path(kFloor / "path_data_files" / "5dd4e2a8d48f840006f1456d.txt", &info);
  EXPECT_EQ(info.waypoints, 21u);
  EXPECT_EQ(info.magnetic, 4638u);
  EXPECT_EQ(info.accelerometer, 4638u);
  EXPECT_EQ(info.gyroscope, 4638u);
  EXPECT_EQ(info.rotation_vector, 4638u);
  ASSERT_EQ(w.samples.size(), 4638u);
  const RawSample& s = w.samples[0];
  // Same timestamp 1574231131784: accel -0.50816345 0.4106598 15.572861, rotation vector
  // 0.033281952 -0.047308132 -0.9347594.
  ASSERT_TRUE(s.accel && s.gyro && s.orientation);
  EXPECT_EQ(*s.accel, Vec3(-0.50816345, 0.4106598, 15.572861));
  EXPECT_EQ(*s.gyro, Vec3(-0.026443481, -0.21984863, -0.2519989));
  const double x = 0.033281952, y = -0.047308132, z = -0.9347594;
  EXPECT_NEAR(s.orientation->w(), std::sqrt(1 - x * x - y * y - z * z), 1e-12);
  EXPECT_NEAR(s.orientation->z(), z, 1e-12);
  std::size_t with_all = 0;
  for (const RawSample& r : w.samples) with_all += r.accel && r.gyro && r.orientation;
  EXPECT_EQ(with_all, w.samples.size());
  // Phone held flat: the tilt-compensated vertical is close to -Z (README: mean Z -29.5 uT).
  EXPECT_GT(s.components()[5], 15.0);
  // Waypoints are sorted although the last one is logged after later sensor lines.
  EXPECT_DOUBLE_EQ(w.waypoints.back().t, 1574231220.770);
}

TEST(IlcImport, CountsAndIgnoresOtherTypes) {
  IlcPathInfo info;
  const Walk w = parse_ilc_path(
      "#\tSiteName:S\tFloorName:F1\n"
      "1000\tTYPE_WIFI\tssid\tbssid\t-50\t2412\t1000\n"
      "1000\tTYPE_WIFI\tssid\tbssid\t-51\t2412\t1000\n"
      "1010\tTYPE_MAGNETIC_FIELD\t1\t2\t3\t3\n"
      "1020\tTYPE_BEACON\tx\n"
      "\n"
      "1030\tTYPE_WAYPOINT\t1.5\t2.5\n",
      "p.txt", "p", &info);
  EXPECT_EQ(info.ignored["TYPE_WIFI"], 2u);
  EXPECT_EQ(info.ignored["TYPE_BEACON"], 1u);
  EXPECT_EQ(w.samples.size(), 1u);
  EXPECT_DOUBLE_EQ(w.samples[0].t, 1.01);
  EXPECT_EQ(w.waypoints.size(), 1u);
  expect_io_error([] { parse_ilc_path("1000\tTYPE_MAGNETIC_FIELD\t1\tx\t3\t3\n", "p.txt", "p"); },
                  IoError::Kind::BadFormat, "p.txt:1: Y 'x' is not a number");
  expect_io_error([] { parse_ilc_path("#\th\n1000\tTYPE_WAYPOINT\t1\n", "p.txt", "p"); }, IoError::Kind::BadFormat,
                  "p.txt:2: TYPE_WAYPOINT needs 2 values");
  expect_io_error([] { parse_ilc_path("garbage line\n", "p.txt", "p"); }, IoError::Kind::BadFormat, "p.txt:1");
}

// Found by fuzz_ilc_path: a rotation vector component of 1e199 overflowed the squared norm, and
// Eigen's normalized() then gave the zero quaternion, which is no rotation.
TEST(IlcImport, HugeRotationVectorStillGivesAUnitQuaternion) {
  const Walk w = parse_ilc_path(
      "1574231131784\tTYPE_ROTATION_VECTOR\t0.1e200\t-016.234848\t2\n"
      "1574231131784\tTYPE_MAGNETIC_FIELD\t-30.141296\t-19747925\t11.69\t7\n",
      "p.txt", "p");
  ASSERT_EQ(w.samples.size(), 1u);
  ASSERT_TRUE(w.samples[0].orientation.has_value());
  const Eigen::Quaterniond& q = *w.samples[0].orientation;
  EXPECT_NEAR(q.norm(), 1.0, 1e-12);
  EXPECT_NEAR(q.x(), 1.0, 1e-12);  // the huge component is the whole direction
}

TEST(IlcImport, PngSizeFromHeader) {
  const std::string bytes = test::read_file(kFloor / "floor_image.png");
  const auto size = png_size(std::vector<std::uint8_t>(bytes.begin(), bytes.end()));
  ASSERT_TRUE(size.has_value());
  EXPECT_EQ(size->width, 800);
  EXPECT_EQ(size->height, 742);
  EXPECT_FALSE(png_size({1, 2, 3}).has_value());
}

class IlcFloor : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { floor_ = new SiteData(import_ilc_floor(kFloor)); }
  static void TearDownTestSuite() {
    delete floor_;
    floor_ = nullptr;
  }
  static SiteData* floor_;
};
SiteData* IlcFloor::floor_ = nullptr;

TEST_F(IlcFloor, MatchesReadmeStatistics) {
  const SiteData& f = *floor_;
  EXPECT_EQ(f.site.name, "杭州大悦城 F8");
  ASSERT_EQ(f.walks.size(), 24u);
  std::size_t waypoints = 0, samples = 0;
  for (const Walk& w : f.walks) {
    waypoints += w.waypoints.size();
    samples += w.samples.size();
  }
  EXPECT_EQ(waypoints, 193u);
  EXPECT_EQ(samples, 44483u);
  EXPECT_EQ(f.walks[0].name, "5dd4da9cd48f840006f144e0");  // files in name order
}

TEST_F(IlcFloor, PlanScaleMatchesReadmeFormula) {
  const FloorPlan& plan = floor_->site.plan;
  EXPECT_EQ(plan.width_px, 800);
  EXPECT_EQ(plan.height_px, 742);
  EXPECT_EQ(plan.image.size(), 139817u);
  EXPECT_EQ(plan.origin_u_px, 0.0);
  EXPECT_EQ(plan.origin_v_px, 742.0);
  EXPECT_NEAR(plan.metres_per_pixel, 0.29602, 1e-4);
  // Every waypoint lands within half a pixel of where the README formula draws it.
  for (const Walk& w : floor_->walks) {
    for (const Waypoint& p : w.waypoints) {
      const double u_ref = p.position.x * 800 / 236.71181213998395;
      const double v_ref = (219.74676479990106 - p.position.y) * 742 / 219.74676479990106;
      double u = 0, v = 0;
      plan.to_pixel(p.position, u, v);
      EXPECT_NEAR(u, u_ref, 0.5);
      EXPECT_NEAR(v, v_ref, 0.5);
    }
  }
  // And the README's example waypoint (149.9641, 108.63473) in particular.
  double u = 0, v = 0;
  plan.to_pixel({149.9641, 108.63473}, u, v);
  EXPECT_NEAR(u, 506.8, 0.5);
  EXPECT_NEAR(v, 375.2, 0.5);
}

// Magnetometer linearly interpolated at t (held constant outside the sample span).
Vec3 interpolate_mag(const Walk& w, double t) {
  const auto it = std::lower_bound(w.samples.begin(), w.samples.end(), t,
                                   [](const RawSample& s, double x) { return s.t < x; });
  if (it == w.samples.begin()) return it->mag;
  if (it == w.samples.end()) return w.samples.back().mag;
  const RawSample& b = *it;
  const RawSample& a = *(it - 1);
  const double f = b.t > a.t ? (t - a.t) / (b.t - a.t) : 0.0;
  return a.mag + f * (b.mag - a.mag);
}

TEST_F(IlcFloor, InterpolatedMagnetometerMatchesReferenceCsv) {
  std::map<std::string, const Walk*> by_name;
  for (const Walk& w : floor_->walks) by_name[w.name] = &w;
  const CsvTable ref = read_csv(kFloor / "waypoint_magnetometer.csv");
  ASSERT_EQ(ref.rows.size(), 193u);
  const std::size_t ct = *ref.column("timestamp_ms"), cx = *ref.column("mx_uT"), cy = *ref.column("my_uT"),
                    cz = *ref.column("mz_uT"), cf = *ref.column("F_uT"), cpx = *ref.column("x_m");
  for (const std::size_t row : {0u, 1u, 2u, 57u, 99u, 150u, 192u}) {
    const CsvRow& r = ref.rows[row];
    const Walk* w = by_name.at(r.fields[0]);
    const double t = ref.number(r, ct) / 1000.0;
    const Vec3 m = interpolate_mag(*w, t);
    SCOPED_TRACE("reference row " + std::to_string(row));
    EXPECT_NEAR(m.x(), ref.number(r, cx), 1e-3);
    EXPECT_NEAR(m.y(), ref.number(r, cy), 1e-3);
    EXPECT_NEAR(m.z(), ref.number(r, cz), 1e-3);
    EXPECT_NEAR(m.norm(), ref.number(r, cf), 1e-3);
    // The waypoint itself is in the walk.
    const bool found = std::any_of(w->waypoints.begin(), w->waypoints.end(),
                                   [&](const Waypoint& p) { return std::fabs(p.t - t) < 1e-6; });
    EXPECT_TRUE(found);
    EXPECT_NEAR(w->position_at(t)->x, ref.number(r, cpx), 1e-4);
  }
}

TEST_F(IlcFloor, SurvivesTheProjectFile) {
  test::TempDir dir;
  Project p;
  p.name = "ILC";
  p.sites.push_back(*floor_);
  const auto file = dir / "ilc.lodestone";
  const auto t0 = std::chrono::steady_clock::now();
  save_project(p, file);
  const auto t1 = std::chrono::steady_clock::now();
  const Project back = load_project(file);
  const auto t2 = std::chrono::steady_clock::now();
  std::cout << "  save " << std::chrono::duration<double, std::milli>(t1 - t0).count() << " ms, load "
            << std::chrono::duration<double, std::milli>(t2 - t1).count() << " ms, "
            << std::filesystem::file_size(file) / 1024 << " KiB\n";
  ASSERT_EQ(back.sites.size(), 1u);
  const SiteData& s = back.sites[0];
  EXPECT_EQ(s.site.name, floor_->site.name);
  EXPECT_EQ(s.site.plan.image, floor_->site.plan.image);
  ASSERT_EQ(s.walks.size(), 24u);
  for (std::size_t i = 0; i < s.walks.size(); ++i) {
    const Walk& a = floor_->walks[i];
    const Walk& b = s.walks[i];
    ASSERT_EQ(a.samples.size(), b.samples.size());
    ASSERT_EQ(a.waypoints.size(), b.waypoints.size());
    for (std::size_t k = 0; k < a.samples.size(); ++k) {
      ASSERT_EQ(a.samples[k].t, b.samples[k].t);
      ASSERT_EQ(a.samples[k].mag, b.samples[k].mag);
      ASSERT_EQ(a.samples[k].orientation.has_value(), b.samples[k].orientation.has_value());
    }
    EXPECT_EQ(a.waypoints.back().position, b.waypoints.back().position);
  }
}

TEST(IlcImport, FloorFolderErrors) {
  test::TempDir dir;
  expect_io_error([&] { import_ilc_floor(dir / "nope"); }, IoError::Kind::NotFound, "nope");
  expect_io_error([&] { import_ilc_floor(dir.path()); }, IoError::Kind::NotFound, "floor_info.json");
  test::write_file(dir / "floor_info.json", R"({"map_info": {"height": 10}})");
  expect_io_error([&] { import_ilc_floor(dir.path()); }, IoError::Kind::BadFormat, "map_info.width");
  test::write_file(dir / "floor_info.json", R"({"map_info": {"height": 10, "width": 20}})");
  expect_io_error([&] { import_ilc_floor(dir.path()); }, IoError::Kind::NotFound, "path_data_files");
  std::filesystem::create_directories(dir / "path_data_files");
  test::write_file(dir / "path_data_files" / "a.txt", "#\tSiteName:X\n1\tTYPE_WAYPOINT\t1\t2\n");
  const SiteData s = import_ilc_floor(dir.path());  // no image: unscaled plan, walks imported
  EXPECT_EQ(s.site.name, "X");
  EXPECT_FALSE(s.site.plan.scaled());
  EXPECT_EQ(s.walks.size(), 1u);
  test::write_file(dir / "floor_image.png", "not a png");
  expect_io_error([&] { import_ilc_floor(dir.path()); }, IoError::Kind::BadFormat, "not a PNG");
}

// parse_ilc_floor is import_ilc_floor without the files: the same site from the same contents.
TEST(IlcImport, InMemoryFloorMatchesTheFolderImport) {
  const SiteData from_folder = import_ilc_floor(kFloor);
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::directory_iterator(kFloor / "path_data_files")) files.push_back(e.path());
  std::sort(files.begin(), files.end());
  std::vector<IlcPathText> paths;
  for (const auto& f : files) paths.push_back({f.stem().string(), test::read_file(f)});
  const std::string png = test::read_file(kFloor / "floor_image.png");
  const SiteData in_memory = parse_ilc_floor(test::read_file(kFloor / "floor_info.json"),
                                             std::vector<std::uint8_t>(png.begin(), png.end()), paths, "F8");
  EXPECT_EQ(in_memory.site.name, from_folder.site.name);
  EXPECT_EQ(in_memory.site.plan.image, from_folder.site.plan.image);
  EXPECT_EQ(in_memory.site.plan.width_px, from_folder.site.plan.width_px);
  EXPECT_EQ(in_memory.site.plan.metres_per_pixel, from_folder.site.plan.metres_per_pixel);
  EXPECT_EQ(in_memory.site.plan.origin_v_px, from_folder.site.plan.origin_v_px);
  ASSERT_EQ(in_memory.walks.size(), from_folder.walks.size());
  for (std::size_t i = 0; i < in_memory.walks.size(); ++i) {
    const Walk &a = in_memory.walks[i], &b = from_folder.walks[i];
    EXPECT_EQ(a.name, b.name);
    EXPECT_EQ(a.sensor_id, b.sensor_id);
    ASSERT_EQ(a.samples.size(), b.samples.size());
    ASSERT_EQ(a.waypoints.size(), b.waypoints.size());
    for (std::size_t k = 0; k < a.samples.size(); ++k) EXPECT_EQ(a.samples[k].mag, b.samples[k].mag);
  }
  // Without an image or path files, and with the folder's errors.
  const SiteData bare = parse_ilc_floor(R"({"map_info": {"height": 10, "width": 20}})", std::nullopt, {}, "F1");
  EXPECT_EQ(bare.site.name, "F1");
  EXPECT_FALSE(bare.site.plan.scaled());
  expect_io_error([] { parse_ilc_floor(R"({"map_info": {"height": 10}})", std::nullopt, {}, "F1"); },
                  IoError::Kind::BadFormat, "F1/floor_info.json: map_info.width");
  expect_io_error([] { parse_ilc_floor("{}", std::vector<std::uint8_t>{1, 2}, {}, "F1"); }, IoError::Kind::BadFormat,
                  "map_info.width");
  expect_io_error(
      [] { parse_ilc_floor(R"({"map_info": {"height": 10, "width": 20}})", std::vector<std::uint8_t>{1, 2}, {}, "F1"); },
      IoError::Kind::BadFormat, "F1/floor_image.png: is not a PNG image");
  expect_io_error([] { parse_ilc_floor(R"({"map_info": {"height": 1, "width": 2}})", std::nullopt, {{"p", "x\n"}}, "F1"); },
                  IoError::Kind::BadFormat, "F1/path_data_files/p.txt:1");
}

}  // namespace
}  // namespace lodestone
