// Odometry shared by RatSLAM and the tracker: per-step body-frame motion from wheel columns (v, w), pedestrian dead
// reckoning on the IMU, or ground truth with the Kok-Solin noise and bias model ("truth-noise").
#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>
#include <random>
#include <string>
#include <string_view>
#include <vector>

#include "motion/odometry_params.h"
#include "survey/walk.h"

namespace lodestone {

// The motion from the previous step to this one: a translation in the body frame at the start of
// the step, then a turn. Every consumer (pose cells, experience map, dead reckoning) applies it in
// that order, so ground-truth increments integrate back exactly.
struct OdometryStep {
  double dt_s = 0.0;
  double forward_m = 0.0;
  double lateral_m = 0.0;   // to the left; zero for wheel odometry, non-zero for hand-held devices
  double dtheta_rad = 0.0;  // heading change, counter-clockwise
};

// A planar pose (site frame or odometry frame), metres and radians.
struct Pose2 {
  double x = 0.0;
  double y = 0.0;
  double th = 0.0;
};

enum class OdometrySource { Columns, Pdr, TruthNoise };
std::string_view odometry_source_key(OdometrySource s);  // "columns", "pdr", "truth-noise"
std::optional<OdometrySource> odometry_source_from_key(std::string_view key);

// Odometry with one step per sample (step 0 is the start: no motion), and what made it.
struct Odometry {
  OdometrySource source = OdometrySource::Columns;
  std::vector<OdometryStep> steps;
  std::string note;  // one line for reports, e.g. the truth-noise model and its seed
  std::size_t steps_detected = 0;  // pdr only
};

// Heading of the device per sample, unwrapped (radians, counter-clockwise from the site x axis):
// the horizontal direction of the device axis that stays most horizontal over the walk (an
// upright tablet's x, a flat phone's y; a fixed choice, so no switching between axes) from the
// orientation quaternions; else the gyroscope integrated about the accelerometer's up; else the
// direction of travel from ground truth (held while standing). A sensor source is used when at
// least half the samples have it, the heading held over its gaps. Empty when none is available.
std::vector<double> device_heading(const Walk& walk);

// Kok & Solin (MFI 2024) odometry from ground truth, per sample k >= 1: the position increment
// rotated into the body frame of sample k-1 plus white noise N(0, pos_noise_var_m2) per axis, and
// the heading increment plus heading_bias_rad_s * dt plus N(0, heading_noise_var_rad2). The body
// frame is the device heading above turned by a constant so that "forward" is the mean direction
// of travel (a constant changes nothing but the forward/lateral labels). The noise comes from a
// 64-bit Mersenne Twister with its own Box-Muller transform, so a seed gives the same odometry
// with every standard library. Throws std::invalid_argument without ground truth per sample.
Odometry truth_noise_odometry(const Walk& walk, const OdometryParams& params);

// Wheel odometry from per-sample forward speed v (m/s) and turn rate w (rad/s): step k moves by
// v[k-1] * dt and w[k-1] * dt (the speed measured up to the step). Sizes must match `t`, values
// must be finite and times non-decreasing (std::invalid_argument otherwise).
Odometry velocity_odometry(const std::vector<double>& t, const std::vector<double>& v, const std::vector<double>& w);
// The columns `v` and `w` (names configurable) of the walk CSV the walk was read from, one row
// per sample in file order. IoError BadFormat when a column is missing, a value is not a finite
// number, or the row count differs from the walk's samples.
Odometry column_odometry(const std::filesystem::path& csv, const Walk& walk, std::string_view v_column = "v",
                         std::string_view w_column = "w");

// Pedestrian dead reckoning: a step is a peak of the accelerometer magnitude above its running
// mean by step_accel_threshold, at least step_min_interval_s after the previous one; each step
// moves step_length_m along the device heading (device_heading()). The heading's offset from the
// walking direction is unknown, so the track is rotated by a constant (harmless after alignment).
// Samples without an accelerometer reading cannot be step peaks. Throws std::invalid_argument when
// fewer than half the samples have one, or without a heading.
Odometry pdr_odometry(const Walk& walk, const OdometryParams& params);

// Dead reckoning: pose k after applying steps 0..k to `start` (step 0 of a walk is no motion).
std::vector<Pose2> integrate_odometry(const std::vector<OdometryStep>& steps, const Pose2& start = {});

// The Gaussian source used by truth-noise odometry (exposed for tests): mt19937_64 with a
// polar Box-Muller transform written here, not std::normal_distribution (whose algorithm differs
// between standard libraries).
class SeededGaussian {
 public:
  explicit SeededGaussian(std::uint64_t seed) : engine_(seed) {}
  double next();  // N(0, 1)

 private:
  std::mt19937_64 engine_;  // its output sequence is fixed by the C++ standard
  bool has_spare_ = false;
  double spare_ = 0.0;
};

}  // namespace lodestone
