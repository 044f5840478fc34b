// The demo robot: a turn-then-drive controller over the lap route, exact true poses, and noisy
// readings and wheel odometry drawn from one seeded Gaussian stream.
#include "sim/robot_run.h"

#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>

namespace lodestone {

namespace {

double wrap_pi(double a) {
  return std::remainder(a, 2.0 * std::numbers::pi);
}

struct Command {
  double v = 0.0, w = 0.0;
};

// The true motion: commands and the poses they lead to, integrated as velocity_odometry() does
// (translate along the heading, then turn).
struct Drive {
  double dt;
  Pose2 pose;
  std::vector<Command> cmds;
  std::vector<Pose2> poses;
  void apply(Command c) {
    cmds.push_back(c);
    pose.x += c.v * dt * std::cos(pose.th);
    pose.y += c.v * dt * std::sin(pose.th);
    pose.th += c.w * dt;
    poses.push_back(pose);
  }
  // Turns towards `target` at `rate`, moving on at `v`, until facing it exactly.
  void turnTowards(const Point2& target, double rate, double v) {
    for (int guard = 0; guard < 100000; ++guard) {
      if (std::abs(wrap_pi(std::atan2(target.y - pose.y, target.x - pose.x) - pose.th)) < 1e-9) return;
      const double nx = pose.x + v * dt * std::cos(pose.th), ny = pose.y + v * dt * std::sin(pose.th);
      const double need = wrap_pi(std::atan2(target.y - ny, target.x - nx) - pose.th);
      if (std::abs(need) <= rate * dt) {
        apply({v, need / dt});
        return;
      }
      apply({v, std::copysign(rate, need)});
    }
  }
  // Drives straight to `target` (faced already) in whole steps at no more than `speed`.
  void driveTo(const Point2& target, double speed) {
    const double len = std::hypot(target.x - pose.x, target.y - pose.y);
    if (len < 1e-12) return;
    const auto n = static_cast<std::size_t>(std::ceil(len / (speed * dt) - 1e-9));
    const double v = len / (static_cast<double>(n) * dt);
    for (std::size_t i = 0; i < n; ++i) apply({v, 0.0});
  }
};

}  // namespace

const std::vector<Point2>& robot_route() {
  static const std::vector<Point2> kRoute = {
      {2.0, 2.0},   {5.5, 2.0},  {9.0, 2.5},  {12.5, 2.5}, {12.5, 6.5}, {9.5, 8.2}, {10.5, 12.0},
      {9.5, 8.2},   {6.5, 8.2},  {3.0, 8.2},  {3.0, 12.5}, {3.0, 8.2},  {2.0, 5.0}};
  return kRoute;
}

Walk RobotRun::walk() const {
  Walk w;
  w.name = name;
  w.sensor_id = "sim:robot";
  w.samples = samples;
  for (const Pose2& p : truth) w.poses.push_back({p.x, p.y});
  return w;
}

RobotRun make_robot_run(const DemoField& field, const RobotRunOptions& o) {
  if (!(o.rate_hz > 0) || !(o.speed_m_s > 0) || !(o.turn_rate_rad_s > 0) || !(o.turn_speed_m_s >= 0) || o.laps < 1)
    throw std::invalid_argument("robot run: rate, speeds and laps must be positive");
  const double dt = 1.0 / o.rate_hz;
  const std::vector<Point2>& route = robot_route();

  // The true motion: for every segment of every lap, turn to face its end, then drive to it.
  Drive drive{dt, {route[0].x, route[0].y, std::atan2(route[1].y - route[0].y, route[1].x - route[0].x)}, {}, {}};
  drive.poses.push_back(drive.pose);
  for (int lap = 0; lap < o.laps; ++lap)
    for (std::size_t i = 0; i < route.size(); ++i) {
      const Point2 target = route[(i + 1) % route.size()];
      drive.turnTowards(target, o.turn_rate_rad_s, o.turn_speed_m_s);
      drive.driveTo(target, o.speed_m_s);
    }
  drive.cmds.push_back({});  // the last sample's command (never integrated)

  RobotRun run;
  run.name = "Demo robot, " + std::to_string(o.laps) + " laps, seed " + std::to_string(o.seed);
  SeededGaussian gauss(o.seed * 0x9E3779B97F4A7C15ULL + 17);
  for (std::size_t k = 0; k < drive.cmds.size(); ++k) {
    const double t = static_cast<double>(k) * dt;
    const Pose2& pose = drive.poses[k];
    // The reading at the true pose: the robot carries the sensor level, y axis forward.
    const Vec3 b = field.field_at({pose.x, pose.y});
    const Vec3 fwd(std::cos(pose.th), std::sin(pose.th), 0.0);
    const Vec3 right(std::sin(pose.th), -std::cos(pose.th), 0.0);
    RawSample s;
    s.t = t;
    s.mag = Vec3(b.dot(right) + o.mag_noise_ut * gauss.next(), b.dot(fwd) + o.mag_noise_ut * gauss.next(),
                 b.z() + o.mag_noise_ut * gauss.next());
    s.accel = Vec3(0.03 * gauss.next(), 0.03 * gauss.next(), 9.81 + 0.03 * gauss.next());
    run.t.push_back(t);
    run.samples.push_back(s);
    run.truth.push_back(pose);
    // The wheels measure the command with noise; a standing robot reads exactly zero speed.
    const Command& c = drive.cmds[k];
    const bool moving = c.v != 0.0 || c.w != 0.0;
    const double nv = gauss.next(), nw = gauss.next();
    run.v.push_back(moving ? c.v + o.v_noise_m_s * nv : 0.0);
    run.w.push_back(moving ? o.gyro_scale * c.w + o.w_noise_rad_s * nw : 0.0);
  }
  run.odometry = velocity_odometry(run.t, run.v, run.w);
  char note[160];
  std::snprintf(note, sizeof note, "simulated wheel odometry: v noise %.3g m/s, w noise %.3g rad/s, gyro scale %.3g, seed %llu",
                o.v_noise_m_s, o.w_noise_rad_s, o.gyro_scale, static_cast<unsigned long long>(o.seed));
  run.odometry.note = note;
  return run;
}

}  // namespace lodestone
