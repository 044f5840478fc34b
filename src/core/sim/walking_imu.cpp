// Synthesising a walker's accelerometer and gyroscope from a walk's ground truth.
#include "sim/walking_imu.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "motion/odometry.h"

namespace lodestone {

void add_walking_imu(Walk& walk, const WalkingImuParams& p, std::uint64_t seed) {
  const std::size_t n = walk.samples.size();
  if (n == 0) return;
  SeededGaussian g(seed);
  // Heading of travel per sample from the truth (held where the walker stands), unwrapped.
  std::vector<double> heading(n, 0.0), along(n, 0.0);
  double h = 0.0, dist = 0.0;
  bool have = false;
  for (std::size_t i = 1; i < n; ++i) {
    const auto a = walk.position_of_sample(i - 1), b = walk.position_of_sample(i);
    if (a && b) {
      const double dx = b->x - a->x, dy = b->y - a->y, d = std::hypot(dx, dy);
      if (d > 1e-6) {
        const double target = std::atan2(dy, dx);
        h = have ? h + std::remainder(target - h, 2.0 * std::numbers::pi) : target;
        have = true;
      }
      dist += d;
    }
    heading[i] = h;
    along[i] = dist;
  }
  if (have)
    for (std::size_t i = 0; i < n && heading[i] == 0.0 && i + 1 < n; ++i) heading[i] = heading[i + 1];
  // Turns take turn_s: the heading smoothed with a moving average over that time.
  std::vector<double> smooth(n);
  for (std::size_t i = 0, lo = 0, hi = 0; i < n; ++i) {
    const double t = walk.samples[i].t;
    while (lo < i && walk.samples[lo].t < t - p.turn_s / 2) ++lo;
    while (hi + 1 < n && walk.samples[hi + 1].t <= t + p.turn_s / 2) ++hi;
    double sum = 0.0;
    for (std::size_t k = lo; k <= hi; ++k) sum += heading[k];
    smooth[i] = sum / static_cast<double>(hi - lo + 1);
  }
  for (std::size_t i = 0; i < n; ++i) {
    RawSample& s = walk.samples[i];
    // One pulse per stride of travel: the phase of the step cycle is the distance walked.
    const double phase = 2.0 * std::numbers::pi * along[i] / p.step_length_m;
    const double moving = i > 0 && along[i] > along[i - 1] ? 1.0 : 0.0;
    // Vertical acceleration of walking is close to a sinusoid at the step rate.
    const double bounce = moving * p.bounce_m_s2 * std::cos(phase);
    s.accel = Vec3(p.accel_noise_m_s2 * g.next(), p.accel_noise_m_s2 * g.next(), 9.81 + bounce + p.accel_noise_m_s2 * g.next());
    const double dt = i > 0 ? walk.samples[i].t - walk.samples[i - 1].t : 0.0;
    const double rate = i > 0 && dt > 0 ? (smooth[i] - smooth[i - 1]) / dt : 0.0;
    s.gyro = Vec3(p.gyro_noise_rad_s * g.next(), p.gyro_noise_rad_s * g.next(),
                  rate + p.gyro_bias_rad_s + p.gyro_noise_rad_s * g.next());
  }
}

}  // namespace lodestone
