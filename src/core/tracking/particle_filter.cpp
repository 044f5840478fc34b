// The particle filter's motion, measurement, resampling and lost-state logic (see the header).
#include "tracking/particle_filter.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace lodestone {

namespace {
constexpr std::size_t kNormalTableBits = 16;
constexpr double kInvSqrt2Pi = 0.3989422804014327;
constexpr double kChi2_95_2dof = 5.991464547107979;  // 95 % quantile of chi-square with 2 dof

// Headings change by a fraction of a turn per step: a conditional turn is exact and far cheaper
// than std::remainder; the loop keeps it right for any input.
double wrap(double a) {
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  while (a > std::numbers::pi) a -= kTwoPi;
  while (a < -std::numbers::pi) a += kTwoPi;
  return a;
}
}  // namespace

ParticleFilter::ParticleFilter(const TrackingMap& map, const TrackerParams& params)
    : map_(map), p_(params) {
  if (p_.particles < 10) throw std::invalid_argument("the tracker needs at least 10 particles");
  if (map_.layers().empty()) throw std::invalid_argument("the tracking map has no layer");
  if (map_.walkable_cells().empty()) throw std::invalid_argument("the tracking map has no walkable area");
  // splitmix64 spreads the seed over the generator's state (never all zero).
  std::uint64_t z = params.seed;
  for (std::uint64_t& word : rng_) {
    z += 0x9E3779B97F4A7C15ull;
    std::uint64_t x = z;
    x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
    x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
    word = x ^ (x >> 31);
  }
  // The table is drawn with the project's own Box-Muller (motion/odometry.h), so a seed gives the
  // same track with every standard library; indexing it costs one generator call per draw.
  SeededGaussian g(params.seed ^ 0x9E3779B97F4A7C15ull);
  normals_.resize(std::size_t{1} << kNormalTableBits);
  for (double& v : normals_) v = g.next();
  update_distance_ = std::max(1e-3, p_.independence_factor * map_.correlation_length_m);
  init_global();
}

// xoshiro256+ (Blackman and Vigna): a few cycles a draw, the same sequence on every platform.
std::uint64_t ParticleFilter::next_random() {
  const std::uint64_t result = rng_[0] + rng_[3];
  const std::uint64_t t = rng_[1] << 17;
  rng_[2] ^= rng_[0];
  rng_[3] ^= rng_[1];
  rng_[1] ^= rng_[2];
  rng_[0] ^= rng_[3];
  rng_[2] ^= t;
  rng_[3] = (rng_[3] << 45) | (rng_[3] >> 19);
  return result;
}

double ParticleFilter::gauss() { return normals_[next_random() >> (64 - kNormalTableBits)]; }
double ParticleFilter::uniform() { return static_cast<double>(next_random() >> 11) * 0x1.0p-53; }

void ParticleFilter::init_known(const Pose2& start, double pos_sd_m, double heading_sd_rad) {
  const auto n = static_cast<std::size_t>(p_.particles);
  particles_.resize(n);
  weights_.assign(n, 1.0 / static_cast<double>(n));
  for (TrackParticle& q : particles_) {
    q.x = start.x + pos_sd_m * gauss();
    q.y = start.y + pos_sd_m * gauss();
    q.th = wrap(start.th + heading_sd_rad * gauss());
    q.bias = p_.bias_sd_rad_s * gauss();
    q.scale = 1.0 + p_.scale_sd * gauss();
  }
  unexplained_m_ = 0;
  lost_ = false;
}

void ParticleFilter::init_global() {
  const auto n = static_cast<std::size_t>(p_.particles);
  particles_.resize(n);
  weights_.assign(n, 1.0 / static_cast<double>(n));
  // Where the device can be recognised from its readings; the unmapped rest of the floor only
  // ever receives particles that walked there.
  const std::vector<int>& cells = map_.mapped_cells().empty() ? map_.walkable_cells() : map_.mapped_cells();
  const double res = map_.resolution_m();
  for (TrackParticle& q : particles_) {
    const Point2 c = map_.centre(cells[static_cast<std::size_t>(uniform() * static_cast<double>(cells.size())) % cells.size()]);
    q.x = c.x + (uniform() - 0.5) * res;
    q.y = c.y + (uniform() - 0.5) * res;
    q.th = (uniform() * 2.0 - 1.0) * std::numbers::pi;
    q.bias = p_.bias_sd_rad_s * gauss();
    q.scale = 1.0 + p_.scale_sd * gauss();
  }
  unexplained_m_ = 0;
}

void ParticleFilter::step(const OdometryStep& odo, const ComponentValues& reading) {
  OdometryStep m = odo;
  if (!std::isfinite(m.forward_m)) m.forward_m = 0.0;
  if (!std::isfinite(m.lateral_m)) m.lateral_m = 0.0;
  if (!std::isfinite(m.dtheta_rad)) m.dtheta_rad = 0.0;
  if (!std::isfinite(m.dt_s) || m.dt_s < 0) m.dt_s = 0.0;
  moved_ = propagate(m);
  weigh(reading, std::hypot(m.forward_m, m.lateral_m));
}

bool ParticleFilter::propagate(const OdometryStep& odo) {
  const double d = std::hypot(odo.forward_m, odo.lateral_m);
  if (d == 0.0 && odo.dtheta_rad == 0.0 && odo.dt_s == 0.0) return false;
  const double pos_sd = p_.pos_sd_per_sqrt_m * std::sqrt(d) + p_.pos_sd_per_sqrt_s * std::sqrt(odo.dt_s);
  const double th_sd = p_.heading_sd_per_sqrt_s * std::sqrt(odo.dt_s) + p_.heading_sd_per_m * d;
  const double scale_sd = p_.scale_walk_per_sqrt_m * std::sqrt(d);
  const double bias_sd = p_.bias_walk_per_sqrt_s * std::sqrt(odo.dt_s);
  bool any = false;
  cells_.resize(particles_.size());
  for (std::size_t i = 0; i < particles_.size(); ++i) {
    if (weights_[i] <= 0.0) continue;
    TrackParticle& q = particles_[i];
    // The step's translation in the body frame at its start, then its turn (motion/odometry.h).
    // Single precision is a 1e-7 rad error on a step of centimetres.
    const float thf = static_cast<float>(q.th);
    const double c = std::cos(thf), s = std::sin(thf);
    q.x += q.scale * (odo.forward_m * c - odo.lateral_m * s) + pos_sd * gauss();
    q.y += q.scale * (odo.forward_m * s + odo.lateral_m * c) + pos_sd * gauss();
    q.th = wrap(q.th + odo.dtheta_rad - q.bias * odo.dt_s + th_sd * gauss());
    if (scale_sd > 0) q.scale = std::clamp(q.scale + scale_sd * gauss(), 0.5, 2.0);
    q.bias += bias_sd * gauss();
    // Steps are a few centimetres: the end point decides whether it crossed a wall or an obstacle.
    const int cell = map_.cell(q.x, q.y);
    cells_[i] = cell;
    if (cell >= 0) {
      any = true;
    } else {
      weights_[i] = 0.0;
    }
  }
  if (!any) {
    declare_lost();
    return false;  // the cells are of the old particles
  }
  return true;
}

void ParticleFilter::weigh(const ComponentValues& reading, double travel_m) {
  const double alpha = std::min(1.0, travel_m / update_distance_);
  if (!(alpha > 0.0)) return;  // standing still: the same reading again is no new evidence
  const auto& layers = map_.layers();
  double z[kComponentCount];
  const TrackingLayer* use[kComponentCount];
  int nl = 0;
  double floor_only = 1.0;
  const double eps = p_.outlier_share;
  for (const TrackingLayer& l : layers) {
    const double v = reading[static_cast<std::size_t>(l.component)];
    if (!std::isfinite(v)) continue;
    z[nl] = v;
    use[nl++] = &l;
    floor_only *= eps / l.value_range_ut;
  }
  if (nl == 0) return;
  ++updates_;
  // predictive: the reading's probability under the part of the cloud where the map has values.
  double prior_sum = 0.0, post_sum = 0.0, predictive = 0.0, mapped_sum = 0.0;
  for (std::size_t i = 0; i < particles_.size(); ++i) {
    const double w = weights_[i];
    if (w <= 0.0) continue;
    prior_sum += w;
    const int c = moved_ ? cells_[i] : map_.cell(particles_[i].x, particles_[i].y);
    if (c < 0) {
      weights_[i] = 0.0;
      continue;
    }
    double lik = 1.0;
    bool mapped = true;
    for (int k = 0; k < nl; ++k) {
      const float m = use[k]->mean_ut[static_cast<std::size_t>(c)];
      const double floor = eps / use[k]->value_range_ut;
      if (!std::isfinite(m)) {
        lik *= floor;  // walkable but unmapped: the reading says nothing for or against it
        mapped = false;
        continue;
      }
      const double sd = use[k]->sd_ut[static_cast<std::size_t>(c)];
      const double r = (z[k] - m) / sd;
      lik *= (1.0 - eps) * kInvSqrt2Pi / sd * std::exp(-0.5 * r * r) + floor;
    }
    if (mapped) {
      predictive += w * lik;
      mapped_sum += w;
    }
    weights_[i] = alpha == 1.0 ? w * lik : w * std::exp(static_cast<float>(alpha) * std::log(static_cast<float>(lik)));
    post_sum += weights_[i];
  }
  if (!(post_sum > 0.0) || !(prior_sum > 0.0)) {
    declare_lost();
    return;
  }
  // The reading's predictive probability under the cloud against the outlier floor's alone: a
  // cloud the map no longer explains, over many correlation lengths, is lost however narrow it is.
  // Only where most of the cloud is on the map: off it, readings carry no evidence either way.
  if (mapped_sum >= 0.5 * prior_sum) unexplained_m_ = predictive / mapped_sum < 2.0 * floor_only ? unexplained_m_ + travel_m : 0.0;
  double sq = 0.0;
  for (double& w : weights_) {
    w /= post_sum;
    sq += w * w;
  }
  if (unexplained_m_ >= p_.lost_after_lengths * update_distance_) {
    declare_lost();
    return;
  }
  if (1.0 / sq < p_.resample_ess_fraction * static_cast<double>(particles_.size())) resample();
  if (lost_ && estimate().spread_m < p_.lost_spread_m) lost_ = false;
}

void ParticleFilter::resample() {
  const std::size_t n = particles_.size();
  scratch_.resize(n);
  const double step = 1.0 / static_cast<double>(n);
  double u = uniform() * step, cum = weights_[0];
  std::size_t j = 0;
  for (std::size_t i = 0; i < n; ++i) {
    while (u > cum && j + 1 < n) cum += weights_[++j];
    scratch_[i] = particles_[j];
    u += step;
  }
  particles_.swap(scratch_);
  std::fill(weights_.begin(), weights_.end(), step);
}

void ParticleFilter::declare_lost() {
  ++lost_events_;
  lost_ = true;
  init_global();
}

TrackEstimate ParticleFilter::estimate() const {
  TrackEstimate e;
  double sw = 0, sx = 0, sy = 0, sc = 0, ss = 0;
  for (std::size_t i = 0; i < particles_.size(); ++i) {
    const double w = weights_[i];
    if (w <= 0) continue;
    sw += w;
    sx += w * particles_[i].x;
    sy += w * particles_[i].y;
    sc += w * std::cos(particles_[i].th);
    ss += w * std::sin(particles_[i].th);
  }
  if (!(sw > 0)) {
    e.lost = true;
    return e;
  }
  e.x = sx / sw;
  e.y = sy / sw;
  e.th = std::atan2(ss, sc);
  double vxx = 0, vyy = 0, vxy = 0, sq = 0;
  for (std::size_t i = 0; i < particles_.size(); ++i) {
    const double w = weights_[i] / sw;
    if (w <= 0) continue;
    const double dx = particles_[i].x - e.x, dy = particles_[i].y - e.y;
    vxx += w * dx * dx;
    vyy += w * dy * dy;
    vxy += w * dx * dy;
    sq += w * w;
  }
  e.var_x = vxx;
  e.var_y = vyy;
  e.cov_xy = vxy;
  e.spread_m = std::sqrt(vxx + vyy);
  const double mid = 0.5 * (vxx + vyy), half = std::sqrt(0.25 * (vxx - vyy) * (vxx - vyy) + vxy * vxy);
  e.ellipse_major_m = std::sqrt(kChi2_95_2dof * std::max(0.0, mid + half));
  e.ellipse_minor_m = std::sqrt(kChi2_95_2dof * std::max(0.0, mid - half));
  e.ellipse_angle_rad = 0.5 * std::atan2(2.0 * vxy, vxx - vyy);
  e.ess = 1.0 / sq;
  e.lost = lost_;
  return e;
}

}  // namespace lodestone
