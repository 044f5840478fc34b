// A wheeled robot driving laps of a scripted route through the demo house: magnetometer
// readings from the demo field with sensor noise, the true poses, and wheel odometry (v, w) with
// noise and a gyro scale error, so geomagnetic RatSLAM can be tried and tested with no recording.
// Everything is deterministic from the seed (SeededGaussian, not std::normal_distribution).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "motion/odometry.h"
#include "sim/demo_site.h"
#include "survey/walk.h"

namespace lodestone {

struct RobotRunOptions {
  std::uint64_t seed = 1;
  int laps = 4;                  // several laps, so places are revisited and loops close
  double rate_hz = 5.0;          // the paper's robot runs at about 5 Hz
  double speed_m_s = 0.5;        // driving speed on straight segments
  double turn_rate_rad_s = 0.6;  // turning at the corners (0.12 rad = 0.7 theta cell per step)
  double turn_speed_m_s = 0.1;   // forward speed while turning (0: turn in place)
  double mag_noise_ut = 0.5;     // Table III: sensor std about 0.5 uT
  // Wheel odometry errors: white noise on the measured speeds and a gyro that over-reads turns
  // by gyro_scale (1.05 as in the benchmark stream), the usual cause of heading drift.
  double v_noise_m_s = 0.02;
  double w_noise_rad_s = 0.02;
  double gyro_scale = 1.05;
  // The closed route driven lap after lap (empty: robot_route()), and, when duration_s > 0, how
  // long to drive: laps are repeated until then and the run is cut there (laps is ignored).
  std::vector<Point2> route;
  double duration_s = 0.0;
  std::string name;  // empty: "Demo robot, N laps, seed S"
};

struct RobotRun {
  std::string name;
  std::vector<double> t;             // s, one per sample
  std::vector<RawSample> samples;    // sensor frame: y forward, x to the right, z up (level robot)
  std::vector<Pose2> truth;          // site frame, one per sample
  std::vector<double> v, w;          // measured wheel speeds (m/s, rad/s) per sample
  Odometry odometry;                 // velocity_odometry(t, v, w), with a note on the error model
  // The run as a walk (samples, poses, name) for code that takes walks.
  Walk walk() const;
};

// The route of one lap through the house's doors (living room, dining room, kitchen, bedroom 2,
// hall, bedroom 1, back to the living room), site metres; it starts and ends at the first point.
const std::vector<Point2>& robot_route();

// Drives options.laps laps of robot_route(): at each corner the robot turns towards the next
// route point (slowly moving on, or in place), then drives straight to it. Sample k's true pose
// follows from command k-1 exactly as
// velocity_odometry() integrates it (translate, then turn). Throws std::invalid_argument for
// non-positive rate, speeds or laps, or a route of fewer than two points.
RobotRun make_robot_run(const DemoField& field, const RobotRunOptions& options = {});

// The paper's four robot runs (Section III-B), in the demo house: three runs up and down between
// rooms of 15 min each, and one 30 min run visiting all rooms, at 5 Hz, from one seed.
std::vector<RobotRunOptions> paper_robot_runs(std::uint64_t seed = 1);

}  // namespace lodestone
