// Parameters of the odometry models (core/motion/odometry.h) for recordings that have no
// odometry of their own; shared by RatSLAM (RatSlamParams::odometry) and the tracker.
#pragma once

#include <cstdint>

namespace lodestone {

struct OdometryParams {
  // "truth-noise": odometry simulated from ground truth as in Kok & Solin (MFI 2024, runSLAM.m /
  // prepareData.m): body-frame position increments plus white noise, heading increments plus a
  // bias and white noise, per sample.
  double pos_noise_var_m2 = 1e-4;      // Kok & Solin driftNoiseParams.sp2
  double heading_noise_var_rad2 = 1e-4;  // Kok & Solin driftNoiseParams.sh2
  double heading_bias_rad_s = 0.005;   // Kok & Solin driftNoiseParams.bias
  std::uint64_t seed = 1;              // fixed, so every run of the same input is identical
  // "pdr": step detection on the accelerometer magnitude, a fixed step length.
  double step_length_m = 0.7;          // a typical adult stride at walking pace
  double step_accel_threshold = 1.2;   // m/s^2 above the running mean of |a| that counts as a step peak
  double step_min_interval_s = 0.3;    // faster than ~3.3 steps/s is not walking
};

}  // namespace lodestone
