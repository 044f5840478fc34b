// The particle filter's step (motion with noise, map lookup, tempered weights, resampling when the
// effective sample size is low) with 2,000 particles from a known start and 20,000 for an unknown
// one, on a GP map of a 10 x 8 m room built from a lawnmower walk. BM_NaiveStep2000 is the
// straightforward transcription in the same run: the GP evaluated at every particle, the standard
// library's normal distribution, multinomial resampling every reading. Targets: 2,000 particles
// under 100 us a step and 20,000 under 1 ms, on one core.
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>

#include "gpmap/gp_fit.h"
#include "gpmap/gp_map.h"
#include "gpmap/gp_observations.h"
#include "tracking/particle_filter.h"
#include "tracking/tracking_map.h"

using namespace lodestone;

namespace {

double field(double x, double y) {
  return 48.0 + 4.0 * std::sin(1.3 * x + 0.4) * std::cos(0.9 * y) + 2.5 * std::cos(0.7 * x - 1.1 * y);
}

Walk survey() {
  Walk w;
  double t = 0;
  for (int row = 0; row <= 16; ++row)
    for (int i = 0; i <= 95; ++i) {
      const double x = row % 2 == 0 ? 0.25 + 0.1 * i : 9.75 - 0.1 * i, y = 0.25 + 0.47 * row;
      RawSample s;
      s.t = t;
      t += 0.1;
      s.mag = Vec3(0.0, 0.6 * field(x, y), -0.8 * field(x, y));
      w.samples.push_back(s);
      w.poses.push_back({x, y});
    }
  return w;
}

struct Fixture {
  Walk walk = survey();
  GpInput in = gp_input_from_walks({walk}, Component::F, 0.1);
  GpFit fit = fit_gp(in);
  GpFieldMap gp{in, fit.hyper};
  TrackingMap map = [this] {
    TrackMapInput t;
    t.site.rooms = {Room{"Room", {{0, 0}, {10, 0}, {10, 8}, {0, 8}}}};
    t.walks = {walk};
    return build_tracking_map(t, TrackMapKind::Gp, {Component::F});
  }();
};

const Fixture& fixture() {
  static const Fixture f;
  return f;
}

// A step along a circle of 3 m radius about the room's centre, and the reading there.
void walk_step(double k, OdometryStep& odo, ComponentValues& reading) {
  odo = {0.1, 0.05, 0.0, 0.05 / 3.0};
  const double a = 0.05 / 3.0 * k;
  const double x = 5 + 3 * std::cos(a), y = 4 + 3 * std::sin(a);
  reading = compute_components(Vec3(0.0, 0.6 * field(x, y), -0.8 * field(x, y)));
}

void run_filter(benchmark::State& state, int particles, bool global) {
  const Fixture& f = fixture();
  TrackerParams p;
  p.particles = particles;
  ParticleFilter pf(f.map, p);
  if (global) {
    pf.init_global();
  } else {
    pf.init_known({8, 4, 1.5707963}, 0.1, 0.05);
  }
  OdometryStep odo;
  ComponentValues reading;
  double k = 0;
  for (auto _ : state) {
    walk_step(k++, odo, reading);
    pf.step(odo, reading);
    benchmark::DoNotOptimize(pf.weights().data());
  }
  state.counters["particles"] = particles;
}

void BM_FilterStep2000(benchmark::State& state) { run_filter(state, 2000, false); }
void BM_GlobalStep20000(benchmark::State& state) { run_filter(state, 20000, true); }

// The straightforward filter: GP predictions per particle, std::normal_distribution, multinomial
// resampling after every reading.
void BM_NaiveStep2000(benchmark::State& state) {
  const Fixture& f = fixture();
  struct P {
    double x, y, th;
  };
  std::mt19937_64 rng(1);
  std::normal_distribution<double> n01(0.0, 1.0);
  std::vector<P> ps(2000);
  for (P& q : ps) q = {8 + 0.1 * n01(rng), 4 + 0.1 * n01(rng), 1.5707963 + 0.05 * n01(rng)};
  std::vector<double> w(ps.size());
  OdometryStep odo;
  ComponentValues reading;
  double k = 0;
  for (auto _ : state) {
    walk_step(k++, odo, reading);
    const double z = reading[static_cast<int>(Component::F)];
    for (std::size_t i = 0; i < ps.size(); ++i) {
      P& q = ps[i];
      q.x += odo.forward_m * std::cos(q.th) + 0.02 * n01(rng);
      q.y += odo.forward_m * std::sin(q.th) + 0.02 * n01(rng);
      q.th += odo.dtheta_rad + 0.01 * n01(rng);
      const GpPrediction g = f.gp.predict(q.x, q.y);
      const double sd = f.gp.reading_sd(g), r = (z - g.mean_ut) / sd;
      w[i] = std::exp(-0.5 * r * r) / sd;
    }
    std::discrete_distribution<std::size_t> pick(w.begin(), w.end());
    std::vector<P> next(ps.size());
    for (P& q : next) q = ps[pick(rng)];
    ps.swap(next);
    benchmark::DoNotOptimize(ps.data());
  }
  state.counters["particles"] = 2000;
}

}  // namespace

BENCHMARK(BM_NaiveStep2000)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_FilterStep2000)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_GlobalStep20000)->Unit(benchmark::kMicrosecond);
BENCHMARK_MAIN();
