// Walk CSV import: standard headers, column maps, validation errors with line numbers, and the
// real Kok-Solin recordings through their preset.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "io/walk_csv.h"
#include "io_test_util.h"

namespace lodestone {
namespace {

using test::expect_io_error;

TEST(WalkCsv, StandardHeaderWithOptionalGroups) {
  const Walk w = parse_walk_csv(
      "t,x,y,mx,my,mz,ax,ay,az,qw,qx,qy,qz,room\n"
      "0,0,0,10,20,-30,0,0,9.8,1,0,0,0,Hall\n"
      "0.1,0.5,0.25,11,21,-31,0,0,9.8,0,0,0,2,Kitchen\n",
      "walk.csv");
  EXPECT_EQ(w.name, "walk");
  ASSERT_EQ(w.samples.size(), 2u);
  ASSERT_EQ(w.poses.size(), 2u);
  EXPECT_EQ(w.poses[1], (Point2{0.5, 0.25}));
  EXPECT_EQ(w.samples[1].mag, Vec3(11, 21, -31));
  ASSERT_TRUE(w.samples[0].accel.has_value());
  EXPECT_FALSE(w.samples[0].gyro.has_value());
  ASSERT_TRUE(w.samples[1].orientation.has_value());
  EXPECT_NEAR(w.samples[1].orientation->z(), 1.0, 1e-12);  // normalized
  EXPECT_EQ(w.rooms, (std::vector<std::string>{"Hall", "Kitchen"}));
  EXPECT_EQ(*w.position_of_sample(1), (Point2{0.5, 0.25}));
}

TEST(WalkCsv, ColumnMapFromSpec) {
  const WalkColumns c = parse_walk_columns(" t=time_s, mx=Bx ,my=By,mz=Bz,x=px,y=py ");
  EXPECT_EQ(c.t, "time_s");
  EXPECT_EQ(c.mx, "Bx");
  EXPECT_EQ(c.qw, "qw");  // not given: standard name
  WalkCsvOptions o;
  o.columns = c;
  o.name = "mapped";
  const Walk w = parse_walk_csv("time_s;px;py;Bx;By;Bz;extra\n1;2;3;4;5;6;x\n2;2;3;4;5;7;y\n", "m.csv", o);
  EXPECT_EQ(w.name, "mapped");
  ASSERT_EQ(w.samples.size(), 2u);
  EXPECT_EQ(w.samples[1].mag, Vec3(4, 5, 7));
  EXPECT_EQ(w.poses[0], (Point2{2, 3}));
  EXPECT_TRUE(w.rooms.empty());
  EXPECT_EQ(parse_walk_columns("mount_yaw_deg=-90").mount_yaw_deg, -90.0);
}

TEST(WalkCsv, ColumnSpecErrors) {
  expect_io_error([] { parse_walk_columns("t=a,speed=b"); }, IoError::Kind::BadFormat, "unknown key 'speed'");
  expect_io_error([] { parse_walk_columns("t=a,t=b"); }, IoError::Kind::BadFormat, "twice");
  expect_io_error([] { parse_walk_columns("t"); }, IoError::Kind::BadFormat, "key=column");
  expect_io_error([] { parse_walk_columns("t="); }, IoError::Kind::BadFormat, "no column name");
  expect_io_error([] { parse_walk_columns("mount_yaw_deg=abc"); }, IoError::Kind::BadFormat, "mount_yaw_deg");
}

TEST(WalkCsv, RejectsBadInputWithLineNumbers) {
  const std::string head = "t,x,y,mx,my,mz\n";
  expect_io_error([] { parse_walk_csv("t,x,y,mx,my\n0,0,0,1,2\n", "a.csv"); }, IoError::Kind::BadFormat,
                  "no column 'mz'");
  expect_io_error([&] { parse_walk_csv(head + "0,0,0,1,2,3\n0.1,0,0,abc,2,3\n", "a.csv"); }, IoError::Kind::BadFormat,
                  "a.csv:3: column 'mx'");
  expect_io_error([&] { parse_walk_csv(head + "0,0,0,1,2,nan\n", "a.csv"); }, IoError::Kind::BadFormat,
                  "a.csv:2: column 'mz': 'nan' is not a finite number");
  expect_io_error([&] { parse_walk_csv(head + "0,0,inf,1,2,3\n", "a.csv"); }, IoError::Kind::BadFormat, "a.csv:2");
  expect_io_error([&] { parse_walk_csv(head + "0,0,0,,2,3\n", "a.csv"); }, IoError::Kind::BadFormat, "empty");
  expect_io_error([&] { parse_walk_csv(head + "0,0,0,45000,2,3\n", "a.csv"); }, IoError::Kind::BadFormat,
                  "nanotesla");
  expect_io_error([&] { parse_walk_csv(head + "1,0,0,1,2,3\n0.5,0,0,1,2,3\n", "a.csv"); }, IoError::Kind::BadFormat,
                  "a.csv:3: time goes backwards");
  expect_io_error([] { parse_walk_csv("t,x,y,mx,my,mz,ax,ay\n0,0,0,1,2,3,0,0\n", "a.csv"); }, IoError::Kind::BadFormat,
                  "accelerometer columns are incomplete (missing 'az')");
  expect_io_error([] { parse_walk_csv("t,x,y,mx,my,mz,qw,qx,qy,qz\n0,0,0,1,2,3,0,0,0,0\n", "a.csv"); },
                  IoError::Kind::BadFormat, "zero length");
  WalkCsvOptions strict;
  strict.max_field_ut = 100;
  expect_io_error([&] { parse_walk_csv(head + "0,0,0,100,100,0\n", "a.csv", strict); }, IoError::Kind::BadFormat,
                  "implausible");
  expect_io_error([] { read_walk_csv("/no/such/walk.csv"); }, IoError::Kind::NotFound, "walk.csv");
}

// Found by review while writing fuzz_walk_csv: a value too long for fixed notation (1e100 uT)
// left the message with the unwritten bytes of the number buffer instead of the number.
TEST(WalkCsv, NamesHugeValuesInMessages) {
  expect_io_error([] { parse_walk_csv("t,x,y,mx,my,mz\n0,0,0,1e100,0,0\n", "a.csv"); }, IoError::Kind::BadFormat,
                  "e+100 uT is implausible");
  expect_io_error([] { parse_walk_csv("t,x,y,mx,my,mz\n1e300,0,0,1,2,3\n0,0,0,1,2,3\n", "a.csv"); },
                  IoError::Kind::BadFormat, "(0 s after 1e+300 s)");
}

// Found by fuzz_walk_csv (its fixed column map): a quaternion component of 1e200 overflowed the
// squared norm, so normalized() gave the zero quaternion instead of a rotation.
TEST(WalkCsv, HugeQuaternionStillGivesAUnitQuaternion) {
  WalkCsvOptions o;
  o.columns = parse_walk_columns("t=time, x=px, y=py, mx=bx, my=by, mz=bz, qw=w, qx=i, qy=j, qz=k");
  const Walk w = parse_walk_csv("time;px;py;bx;by;bz;w;i;j;k;e\n2;3;1;24;0;30;0;0;01e200;0;ki\n", "q.csv", o);
  ASSERT_EQ(w.samples.size(), 1u);
  ASSERT_TRUE(w.samples[0].orientation.has_value());
  EXPECT_NEAR(w.samples[0].orientation->norm(), 1.0, 1e-12);
  EXPECT_NEAR(w.samples[0].orientation->y(), 1.0, 1e-12);
}

// Found by review with fuzz_walk_csv: mount_yaw_deg=1e308 overflowed to inf in radians and made
// every orientation NaN. A turn more or less is the same mount.
TEST(WalkCsv, MountYawOfManyTurns) {
  const std::string csv = "t,x,y,mx,my,mz,qw,qx,qy,qz\n0,0,0,1,2,3,1,0,0,0\n";
  WalkCsvOptions o;
  o.columns = parse_walk_columns("mount_yaw_deg=1e308");
  const Eigen::Quaterniond q = *parse_walk_csv(csv, "m.csv", o).samples[0].orientation;
  EXPECT_TRUE(std::isfinite(q.w()) && std::isfinite(q.z()));
  EXPECT_NEAR(q.norm(), 1.0, 1e-12);
  o.columns = parse_walk_columns("mount_yaw_deg=450");
  const Eigen::Quaterniond turn = *parse_walk_csv(csv, "m.csv", o).samples[0].orientation;
  o.columns = parse_walk_columns("mount_yaw_deg=90");
  EXPECT_TRUE(turn.isApprox(*parse_walk_csv(csv, "m.csv", o).samples[0].orientation, 1e-12));
}

TEST(WalkCsv, KokSolinPresetAndDetection) {
  EXPECT_TRUE(is_kok_solin_header({"t_s", "tm_s", "x_m", "y_m", "z_m", "xs_m", "ys_m", "zs_m", "qw", "qx", "qy", "qz",
                                   "mx_uT", "my_uT", "mz_uT"}));
  EXPECT_FALSE(is_kok_solin_header({"t", "x", "y", "mx", "my", "mz"}));
  const WalkColumns k = kok_solin_columns();
  EXPECT_EQ(k.t, "t_s");
  EXPECT_EQ(k.x, "x_m");
  EXPECT_EQ(k.mz, "mz_uT");
  EXPECT_EQ(k.mount_yaw_deg, 90.0);
}

TEST(WalkCsv, KokSolinEightImportsWithGroundTruth) {
  const Walk w = read_walk_csv(test::dataset("kok-solin-1d-magslam/eight.csv"));  // header auto-detected
  EXPECT_EQ(w.name, "eight");
  ASSERT_EQ(w.samples.size(), 466u);
  EXPECT_NEAR(w.duration(), 46.5, 0.05);
  ASSERT_EQ(w.poses.size(), 466u);
  // First data row: 0.002298,0,0,0,...,0.797773,0.60291,-0.00327383,-0.00687698,-44.1198,-11.3478,1.49682
  EXPECT_DOUBLE_EQ(w.samples[0].t, 0.002298);
  EXPECT_EQ(w.samples[0].mag, Vec3(-44.1198, -11.3478, 1.49682));
  EXPECT_EQ(w.poses[0], (Point2{0, 0}));
  EXPECT_EQ(w.poses[1], (Point2{0.000172, -0.00109}));
  // Mean F as in the README (45.8 +- 3.8 uT).
  double sum_f = 0, sum_v = 0, sum_v2 = 0;
  for (const RawSample& s : w.samples) {
    const ComponentValues c = s.components();
    sum_f += c[3];
    sum_v += c[5];
    sum_v2 += c[5] * c[5];
  }
  const double n = static_cast<double>(w.samples.size());
  EXPECT_NEAR(sum_f / n, 45.8, 0.1);
  // With the preset's mount rotation the tilt-compensated vertical field is steady and points down.
  const double mean_v = sum_v / n;
  const double sd_v = std::sqrt(sum_v2 / n - mean_v * mean_v);
  EXPECT_NEAR(mean_v, 41.7, 0.5);
  EXPECT_LT(sd_v, 2.5);
}

TEST(WalkCsv, KokSolinOthersImport) {
  EXPECT_EQ(read_walk_csv(test::dataset("kok-solin-1d-magslam/square.csv")).samples.size(), 747u);
  const Walk lib = read_walk_csv(test::dataset("kok-solin-1d-magslam/library.csv"));
  EXPECT_EQ(lib.samples.size(), 1585u);
  EXPECT_NEAR(lib.duration(), 158.5, 0.1);
}

}  // namespace
}  // namespace lodestone
