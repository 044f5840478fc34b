// A walking person's IMU for a simulated walk: the accelerometer bounces once per step (gravity
// plus a vertical sinusoid at the step rate) and the gyroscope turns with the walk's heading
// (turns spread over a fraction of a second, a constant bias, white noise). What pedestrian dead
// reckoning (core/motion pdr_odometry) reads on a hand-held phone, for demo and test walks.
#pragma once

#include <cstdint>

#include "survey/walk.h"

namespace lodestone {

struct WalkingImuParams {
  double step_length_m = 0.65;    // the walker's true stride (PDR assumes its own, 0.7 m by default)
  double bounce_m_s2 = 2.5;       // amplitude of the vertical acceleration at the step rate
  double accel_noise_m_s2 = 0.05;
  double gyro_bias_rad_s = 0.01;  // an uncalibrated MEMS gyroscope
  double gyro_noise_rad_s = 0.02;
  double turn_s = 0.4;            // how long a corner takes
};

// Sets accel and gyro on every sample of `walk` (device held level, screen up: gravity on +z,
// turns about +z) from its ground truth; samples without ground truth keep a still IMU. Leaves the
// magnetometer and the truth as they are. Deterministic for a seed.
void add_walking_imu(Walk& walk, const WalkingImuParams& params, std::uint64_t seed);

}  // namespace lodestone
