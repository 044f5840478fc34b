// Odometry: the truth-noise model (exact without noise, reproducible with a seed, the stated
// noise statistics), device heading, wheel columns, PDR, dead reckoning and rigid alignment.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "io/io_error.h"
#include "motion/odometry.h"
#include "ratslam/trajectory_metrics.h"

using namespace lodestone;

namespace {

constexpr double kPi = std::numbers::pi;

// A walk around a circle of radius 3 m at 1 m/s and 10 Hz, the device held upright (its y axis
// up, as the Kok-Solin iPad) with its -z axis pointing along the walk.
Walk circle_walk(int n = 400) {
  Walk w;
  w.name = "circle";
  for (int i = 0; i < n; ++i) {
    const double t = 0.1 * i, a = t / 3.0;
    RawSample s;
    s.t = t;
    s.mag = Vec3(20, 0, -40);
    const double travel = a + kPi / 2;
    // Device frame: x right, y up, -z forward. World: forward = (cos, sin, 0), up = z.
    Eigen::Matrix3d r;
    const Vec3 fwd(std::cos(travel), std::sin(travel), 0), up(0, 0, 1), right = fwd.cross(up);
    r.col(0) = right;
    r.col(1) = up;
    r.col(2) = -fwd;
    s.orientation = Eigen::Quaterniond(r);
    w.samples.push_back(s);
    w.poses.push_back({3 * std::cos(a), 3 * std::sin(a)});
  }
  return w;
}

std::vector<Point2> xy(const std::vector<Pose2>& p) {
  std::vector<Point2> out;
  for (const auto& q : p) out.push_back({q.x, q.y});
  return out;
}

}  // namespace

TEST(Odometry, DeviceHeadingUsesTheMostHorizontalAxis) {
  const Walk w = circle_walk();
  const std::vector<double> h = device_heading(w);
  ASSERT_EQ(h.size(), w.samples.size());
  // The chosen axis turns with the walk: 1/3 rad per second.
  EXPECT_NEAR(h[300] - h[0], 30 * 0.1 * 10 / 3.0, 1e-9);
}

TEST(Odometry, TruthNoiseWithoutNoiseReproducesTheTruth) {
  const Walk w = circle_walk();
  OdometryParams p;
  p.pos_noise_var_m2 = 0;
  p.heading_noise_var_rad2 = 0;
  p.heading_bias_rad_s = 0;
  const Odometry odo = truth_noise_odometry(w, p);
  ASSERT_EQ(odo.steps.size(), w.samples.size());
  EXPECT_EQ(odo.steps[0].forward_m, 0.0);
  // Forward is the direction of travel: 0.1 m per step, almost no lateral motion.
  EXPECT_NEAR(odo.steps[10].forward_m, 0.1, 1e-3);
  EXPECT_NEAR(odo.steps[10].lateral_m, 0.0, 5e-3);
  std::vector<Point2> truth(w.poses.begin(), w.poses.end());
  EXPECT_LT(absolute_trajectory_error(xy(integrate_odometry(odo.steps)), truth), 1e-9);
  EXPECT_NE(odo.note.find("truth-noise"), std::string::npos);
}

TEST(Odometry, TruthNoiseIsReproducibleAndHasTheStatedStatistics) {
  const Walk w = circle_walk(4000);
  OdometryParams p;  // Kok-Solin: var 1e-4 m^2, var 1e-4 rad^2, bias 0.005 rad/s
  p.seed = 42;
  const Odometry a = truth_noise_odometry(w, p), b = truth_noise_odometry(w, p);
  p.seed = 43;
  const Odometry c = truth_noise_odometry(w, p);
  p.pos_noise_var_m2 = p.heading_noise_var_rad2 = p.heading_bias_rad_s = 0;
  const Odometry clean = truth_noise_odometry(w, p);
  double sum_h = 0, sum_h2 = 0, sum_f2 = 0;
  bool same = true, differs = false;
  for (size_t k = 1; k < a.steps.size(); ++k) {
    same = same && a.steps[k].forward_m == b.steps[k].forward_m && a.steps[k].dtheta_rad == b.steps[k].dtheta_rad;
    differs = differs || a.steps[k].forward_m != c.steps[k].forward_m;
    const double eh = a.steps[k].dtheta_rad - clean.steps[k].dtheta_rad;
    const double ef = a.steps[k].forward_m - clean.steps[k].forward_m;
    sum_h += eh;
    sum_h2 += eh * eh;
    sum_f2 += ef * ef;
  }
  const double n = double(a.steps.size() - 1);
  EXPECT_TRUE(same);
  EXPECT_TRUE(differs);
  EXPECT_NEAR(sum_h / n, 0.005 * 0.1, 0.0004);  // bias per 0.1 s step, +- 1.3 standard errors
  const double var_h = sum_h2 / n - (sum_h / n) * (sum_h / n);
  EXPECT_NEAR(var_h, 1e-4, 0.1e-4);
  EXPECT_NEAR(sum_f2 / n, 1e-4, 0.1e-4);
}

TEST(Odometry, SeededGaussianIsStandardNormal) {
  SeededGaussian g(1);
  double s = 0, s2 = 0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double v = g.next();
    s += v;
    s2 += v * v;
  }
  EXPECT_NEAR(s / n, 0.0, 0.01);
  EXPECT_NEAR(s2 / n, 1.0, 0.01);
  SeededGaussian a(5), b(5);
  for (int i = 0; i < 10; ++i) EXPECT_EQ(a.next(), b.next());
}

TEST(Odometry, TruthNoiseNeedsGroundTruth) {
  Walk w;
  w.samples.resize(3);
  EXPECT_THROW(truth_noise_odometry(w, {}), std::invalid_argument);
}

TEST(Odometry, VelocityColumnsIntegrateToAnArc) {
  std::vector<double> t, v, w;
  for (int i = 0; i <= 100; ++i) {
    t.push_back(0.1 * i);
    v.push_back(1.0);
    w.push_back(0.1);
  }
  const Odometry odo = velocity_odometry(t, v, w);
  const std::vector<Pose2> p = integrate_odometry(odo.steps);
  EXPECT_NEAR(p.back().th, 1.0, 1e-12);  // 10 s at 0.1 rad/s
  // A circle of radius 10 m after 10 m of arc: chord 2 R sin(0.5) (first-order integration: 1 %).
  EXPECT_NEAR(std::hypot(p.back().x, p.back().y), 20 * std::sin(0.5), 0.1);
  v[3] = std::nan("");
  EXPECT_THROW(velocity_odometry(t, v, w), std::invalid_argument);
}

TEST(Odometry, ColumnOdometryReadsTheWalkCsv) {
  const auto path = std::filesystem::temp_directory_path() / "lodestone_ratslam_columns.csv";
  {
    std::ofstream out(path);
    out << "t,x,y,mx,my,mz,v,w\n0,0,0,1,2,3,0.5,0\n0.5,0.25,0,1,2,3,0.5,0.2\n1.0,0.5,0,1,2,3,0,0\n";
  }
  Walk w;
  w.samples.resize(3);
  for (int i = 0; i < 3; ++i) w.samples[static_cast<size_t>(i)].t = 0.5 * i;
  const Odometry odo = column_odometry(path, w);
  ASSERT_EQ(odo.steps.size(), 3u);
  EXPECT_DOUBLE_EQ(odo.steps[1].forward_m, 0.25);
  EXPECT_DOUBLE_EQ(odo.steps[2].dtheta_rad, 0.1);
  EXPECT_THROW(column_odometry(path, w, "speed"), IoError);
  w.samples.pop_back();
  EXPECT_THROW(column_odometry(path, w), IoError);
  std::filesystem::remove(path);
}

TEST(Odometry, PdrCountsStepsFromTheAccelerometer) {
  Walk w = circle_walk(200);
  for (size_t i = 0; i < w.samples.size(); ++i) {
    // 2 steps per second: a 3 m/s^2 bump every 5th sample on top of gravity.
    const double bump = i % 5 == 2 ? 3.0 : 0.0;
    w.samples[i].accel = Vec3(0, 9.81 + bump, 0);
  }
  OdometryParams p;
  const Odometry odo = pdr_odometry(w, p);
  EXPECT_NEAR(double(odo.steps_detected), 40.0, 1.0);
  double walked = 0;
  for (const auto& s : odo.steps) walked += s.forward_m;
  EXPECT_NEAR(walked, odo.steps_detected * p.step_length_m, 1e-9);
  Walk bare = circle_walk(10);
  EXPECT_THROW(pdr_odometry(bare, p), std::invalid_argument);
}

TEST(TrajectoryMetrics, RigidAlignmentRecoversRotationAndTranslation) {
  std::vector<Point2> truth, est;
  for (int i = 0; i < 50; ++i) truth.push_back({std::cos(0.3 * i) * (1 + 0.1 * i), std::sin(0.2 * i)});
  const double a = 0.7;
  for (const auto& p : truth) est.push_back({std::cos(a) * p.x - std::sin(a) * p.y + 3, std::sin(a) * p.x + std::cos(a) * p.y - 2});
  const RigidAlignment2D al = align_rigid_2d(est, truth);
  EXPECT_NEAR(al.rotation_rad, -a, 1e-12);
  EXPECT_LT(al.rmse_m, 1e-12);
  // No scale: a trajectory shrunk by half keeps an error.
  for (auto& p : est) p = {p.x * 0.5, p.y * 0.5};
  EXPECT_GT(absolute_trajectory_error(est, truth), 0.1);
  EXPECT_THROW(align_rigid_2d({}, {}), std::invalid_argument);
}
