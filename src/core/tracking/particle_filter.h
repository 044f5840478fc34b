// A particle filter that follows a moving device on a magnetic map: each particle is a pose (x, y,
// heading) with its own odometry heading-rate bias and scale. Odometry moves the particles with
// process noise; a reading weighs them by the map's predictive mean and sd at each particle,
// tempered so that one map correlation length of travel counts as a fixed number of independent
// readings (readings closer together than that are not independent evidence); a particle where the
// map has no value gets only the outlier floor, one that leaves the walkable area dies; resampling
// is systematic when the effective sample size falls below a fraction of the particles. When the map stops explaining the
// readings (only the outlier floor does, update after update) or every particle has died, the
// filter says it is lost and spreads its particles over the whole walkable area again.
#pragma once

#include <cstdint>
#include <vector>

#include "field/field_components.h"
#include "motion/odometry.h"
#include "tracking/tracking_map.h"

namespace lodestone {

struct TrackerParams {
  int particles = 2000;
  std::uint64_t seed = 1;
  // Process noise per odometry step of distance d and duration dt. Position: sd
  // pos_sd_per_sqrt_m * sqrt(d) + pos_sd_per_sqrt_s * sqrt(dt) per axis; heading:
  // heading_sd_per_sqrt_s * sqrt(dt) + heading_sd_per_m * d (radians). The defaults cover
  // hand-held and wheeled odometry of a few per cent drift, not one recording's noise model.
  double pos_sd_per_sqrt_m = 0.05;
  double pos_sd_per_sqrt_s = 0.01;
  double heading_sd_per_sqrt_s = 0.03;
  double heading_sd_per_m = 0.02;
  // Odometry scale (1 = exact distances) and heading-rate bias (rad/s): initial sds and random walks.
  double scale_sd = 0.05;
  double scale_walk_per_sqrt_m = 0.005;
  double bias_sd_rad_s = 0.02;   // an uncalibrated MEMS gyroscope: about 1 deg/s
  double bias_walk_per_sqrt_s = 0.0005;
  // Robust likelihood: this share of a reading's probability is uniform over the plausible range.
  double outlier_share = 0.05;
  // Readings closer together than the map's correlation length are not independent: each reading's
  // likelihood is raised to the power (travel since the previous reading) / (this factor x the
  // correlation length), so one correlation length of travel weighs as much as 1 / factor readings.
  double independence_factor = 0.5;
  double resample_ess_fraction = 0.5;
  // Lost: the readings over this many independence lengths of travel, one after another, are
  // explained by the outlier floor alone.
  double lost_after_lengths = 10.0;
  double lost_spread_m = 3.0;            // after a lost event, "lost" until the spread is below this
};

struct TrackParticle {
  double x = 0, y = 0, th = 0;
  double bias = 0;    // rad/s subtracted from the odometry's heading rate
  double scale = 1;   // factor on the odometry's distances
};

struct TrackEstimate {
  double x = 0, y = 0, th = 0;
  double var_x = 0, var_y = 0, cov_xy = 0;
  double spread_m = 0;      // sqrt of the trace of the position covariance
  // 95 % ellipse of the position: semi-axes and the angle of the major one (radians from +x).
  double ellipse_major_m = 0, ellipse_minor_m = 0, ellipse_angle_rad = 0;
  bool lost = false;
  double ess = 0;           // effective sample size
};

class ParticleFilter {
 public:
  // `map` must outlive the filter. Throws std::invalid_argument for fewer than 10 particles or a
  // map without a layer.
  ParticleFilter(const TrackingMap& map, const TrackerParams& params);

  // Particles around a known pose (position sd in metres, heading sd in radians).
  void init_known(const Pose2& start, double pos_sd_m, double heading_sd_rad);
  // Particles uniform over the walkable area, headings uniform.
  void init_global();

  // One sample: its odometry step (the motion since the previous sample) moves every particle, and
  // its reading of the map's components (ComponentValues; NaN components are not used) weighs them,
  // tempered by the travel (see TrackerParams::independence_factor; standing still weighs nothing).
  void step(const OdometryStep& odo, const ComponentValues& reading);

  TrackEstimate estimate() const;
  const std::vector<TrackParticle>& particles() const { return particles_; }
  const std::vector<double>& weights() const { return weights_; }
  int lost_events() const { return lost_events_; }
  long long updates() const { return updates_; }
  // Travel over which readings count as one independent reading.
  double update_distance_m() const { return update_distance_; }

 private:
  std::uint64_t next_random();
  double gauss();
  double uniform();  // [0, 1)
  bool propagate(const OdometryStep& odo);  // false when nothing moved (or the cloud was lost)
  void weigh(const ComponentValues& reading, double travel_m);
  void resample();
  void declare_lost();

  const TrackingMap& map_;
  TrackerParams p_;
  std::uint64_t rng_[4] = {};
  std::vector<double> normals_;  // a table of N(0, 1) draws indexed by the generator (fast, reproducible)
  std::vector<TrackParticle> particles_, scratch_;
  std::vector<double> weights_, scratch_w_;
  std::vector<int> cells_;  // each particle's map cell after the last move
  bool moved_ = false;      // cells_ is current
  double update_distance_ = 1.0;
  double unexplained_m_ = 0.0;  // travel over which only the outlier floor explained the readings
  int lost_events_ = 0;
  bool lost_ = false;
  long long updates_ = 0;
};

}  // namespace lodestone
