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
  const std::vector<Point2>& route = o.route.empty() ? robot_route() : o.route;
  if (route.size() < 2) throw std::invalid_argument("robot run: a route needs at least two points");
  if (!(o.duration_s >= 0)) throw std::invalid_argument("robot run: the duration must not be negative");

  // The true motion: for every segment of every lap, turn to face its end, then drive to it.
  Drive drive{dt, {route[0].x, route[0].y, std::atan2(route[1].y - route[0].y, route[1].x - route[0].x)}, {}, {}};
  drive.poses.push_back(drive.pose);
  const auto wanted = static_cast<std::size_t>(std::llround(o.duration_s * o.rate_hz)) + 1;
  auto drive_lap = [&] {
    for (std::size_t i = 0; i < route.size(); ++i) {
      const Point2 target = route[(i + 1) % route.size()];
      drive.turnTowards(target, o.turn_rate_rad_s, o.turn_speed_m_s);
      drive.driveTo(target, o.speed_m_s);
    }
  };
  if (o.duration_s > 0) {
    while (drive.poses.size() < wanted) drive_lap();
    drive.poses.resize(wanted);  // cut mid-lap at the duration
    drive.cmds.resize(wanted - 1);
  } else {
    for (int lap = 0; lap < o.laps; ++lap) drive_lap();
  }
  drive.cmds.push_back({});  // the last sample's command (never integrated)

  RobotRun run;
  run.name = !o.name.empty() ? o.name
                             : "Demo robot, " + std::to_string(o.laps) + " laps, seed " + std::to_string(o.seed);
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

std::vector<RobotRunOptions> paper_robot_runs(std::uint64_t seed) {
  // Up and down: out along a stretch of robot_route() and back the same way (its doors are known
  // to be passable), so the route stays closed for the lap logic.
  const auto& r = robot_route();
  auto up_and_down = [&](std::initializer_list<std::size_t> idx) {
    std::vector<Point2> out;
    for (std::size_t i : idx) out.push_back(r[i]);
    for (std::size_t k = out.size() - 1; k-- > 1;) out.push_back(out[k]);
    return out;
  };
  auto run = [&](std::string name, std::vector<Point2> route, double minutes, std::uint64_t s) {
    RobotRunOptions o;
    o.seed = s;
    o.name = std::move(name);
    o.route = std::move(route);
    o.duration_s = minutes * 60.0;
    return o;
  };
  return {run("Run 1: living room - dining room - kitchen, up and down, 15 min", up_and_down({0, 1, 2, 3, 4}), 15, seed),
          run("Run 2: hall - kitchen - bedroom 2, up and down, 15 min", up_and_down({9, 8, 5, 6}), 15, seed + 1),
          run("Run 3: living room - hall - bedroom 1, up and down, 15 min", up_and_down({0, 12, 11, 10}), 15, seed + 2),
          run("Run 4: all rooms, 30 min", r, 30, seed + 3)};
}

}  // namespace lodestone
