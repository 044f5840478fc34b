// The Localize page's live update: one magnetometer sample located against 10^4 cells
// (Algorithm 1, X'Y'Z', core Localizer, as LiveLocalizationModel::processSample does) and, every
// second sample, the published frame's k best cells and the posterior image (25 Hz of a 50 Hz
// stream). Target: under 10 % of one core at 50 Hz, i.e. under 2 ms of CPU per update. The counter
// budget_ratio is CPU time per update / 2 ms (printed with an "s" suffix, as Google Benchmark shows
// inverted rates): below 1 meets the target; times 10 it is the percentage of one core at 50 Hz.
// BM_NaiveAlgorithm1_10k, measured in the same run, is Algorithm 1 transcribed directly (exp per
// component, no log domain) over the same 10^4 cells: the baseline the ratio is read against.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

#include "fingerprint/localizer.h"
#include "survey/project.h"
#if LODESTONE_BENCH_WITH_MODELS
#include "posterior_image.h"
#endif

using namespace lodestone;

namespace {

constexpr int kSide = 100;  // 100 x 100 cells of 1 m: 10^4

Vec3 field(double x, double y) {
  return {5 * std::sin(0.7 * x) + 3 * std::cos(0.4 * y), 19.5 + 4 * std::cos(0.5 * x + 0.3 * y),
          -44.6 + 6 * std::sin(0.3 * x - 0.6 * y)};
}

const SiteData& site() {
  static const SiteData sd = [] {
    SiteData s;
    s.site.name = "bench";
    s.site.grid_cell_m = 1.0;
    std::mt19937_64 rng(42);
    std::normal_distribution<double> noise(0.0, 0.5);
    for (int i = 0; i < kSide * kSide; ++i) {
      Fingerprint f;
      f.position = {i % kSide + 0.5, i / kSide + 0.5};
      f.mean = compute_components(field(f.position.x, f.position.y) + Vec3(noise(rng), noise(rng), noise(rng)));
      f.sample_count = 1;
      s.fingerprints.push_back(f);
    }
    return s;
  }();
  return sd;
}

// A walk's readings: 256 points along a diagonal, the field plus sensor noise.
std::vector<ComponentValues> readings() {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> noise(0.0, 0.5);
  std::vector<ComponentValues> z;
  for (int i = 0; i < 256; ++i) {
    const double t = 0.3 * i;
    z.push_back(compute_components(field(10 + t, 20 + 0.5 * t) + Vec3(noise(rng), noise(rng), noise(rng))));
  }
  return z;
}

void set_counters(benchmark::State& state) {
  // CPU seconds per update / 0.002 s: kIsRate divides iterations * 0.002 by the CPU time, kInvert flips it.
  state.counters["budget_ratio"] = benchmark::Counter(static_cast<double>(state.iterations()) * 0.002,
                                                      benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

void BM_LiveUpdate10k(benchmark::State& state) {
  const SiteData& sd = site();
  const FingerprintDb db(sd.fingerprints, sd.site);
  LocalizerParams p;
  p.model.components = ComponentSet::XYZ;
  Localizer loc(db, p);
#if LODESTONE_BENCH_WITH_MODELS
  models::PosteriorImage image;
  image.setSite(&sd);
#endif
  const std::vector<ComponentValues> z = readings();
  std::vector<int> idx(db.size());
  size_t i = 0;
  for (auto _ : state) {
    const Estimate e = loc.locate(z[i % z.size()]);
    benchmark::DoNotOptimize(e);
    if (i % 2 == 0) {  // the 25 Hz published frame
      const std::vector<double>& w = loc.last_weights();
      std::iota(idx.begin(), idx.end(), 0);
      std::partial_sort(idx.begin(), idx.begin() + 5, idx.end(),
                        [&w](int a, int b) { return w[static_cast<size_t>(a)] > w[static_cast<size_t>(b)]; });
      benchmark::DoNotOptimize(idx.data());
#if LODESTONE_BENCH_WITH_MODELS
      benchmark::DoNotOptimize(image.render(w, -6.0, 0.0));
#endif
    }
    ++i;
  }
  set_counters(state);
  state.SetLabel(LODESTONE_BENCH_WITH_MODELS ? "locate + k best + posterior image" : "locate + k best (no models library)");
}
BENCHMARK(BM_LiveUpdate10k)->Unit(benchmark::kMicrosecond);

// Only the per-sample part (the frames are coalesced; a slower publisher does not cost more).
void BM_LocateOnly10k(benchmark::State& state) {
  const SiteData& sd = site();
  const FingerprintDb db(sd.fingerprints, sd.site);
  LocalizerParams p;
  p.model.components = ComponentSet::XYZ;
  Localizer loc(db, p);
  const std::vector<ComponentValues> z = readings();
  size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(loc.locate(z[i++ % z.size()]));
  set_counters(state);
}
BENCHMARK(BM_LocateOnly10k)->Unit(benchmark::kMicrosecond);

// Baseline: Algorithm 1 as printed (kernel corrected): w = prod exp(-d^2 / 2 sigma^2), then eq. (8).
void BM_NaiveAlgorithm1_10k(benchmark::State& state) {
  const SiteData& sd = site();
  const FingerprintDb db(sd.fingerprints, sd.site);
  const std::vector<ComponentValues> z = readings();
  const double s2 = 2 * 2.0 * 2.0;
  size_t k = 0;
  for (auto _ : state) {
    const ComponentValues& q = z[k++ % z.size()];
    double sw = 0, sx = 0, sy = 0;
    for (size_t i = 0; i < db.size(); ++i) {
      double w = 1;
      for (Component c : {Component::Xs, Component::Ys, Component::Zs}) {
        const double d = value(q, c) - db.value(i, c);
        w *= std::exp(-d * d / s2);
      }
      sw += w;
      sx += w * db.x(i);
      sy += w * db.y(i);
    }
    benchmark::DoNotOptimize(sx / sw + sy / sw);
  }
  set_counters(state);
}
BENCHMARK(BM_NaiveAlgorithm1_10k)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
