// Localization speed: one query against 10^3..10^5 fingerprints (F and XYZ), and a full
// leave-one-out evaluation of 10^4. Targets: XYZ against 10^4 in <= 30 us, leave-one-out
// of 10^4 in < 1 s on one core. BM_NaiveXyz10k is the baseline measured in the same run: a direct
// transcription of Algorithm 1 (exp per component, no log domain, no cut-off).
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>

#include "fingerprint/evaluation.h"

using namespace lodestone;

namespace {

// A synthetic but realistic database: a smooth random field over a square of side sqrt(n) metres.
FingerprintDb make_db(size_t n) {
  std::mt19937_64 rng(42);
  std::normal_distribution<double> noise(0.0, 0.5);
  FingerprintDb db;
  const double side = std::sqrt(static_cast<double>(n));
  for (size_t i = 0; i < n; ++i) {
    const double x = static_cast<double>(i % static_cast<size_t>(side)) + 0.5;
    const double y = std::floor(static_cast<double>(i) / side) + 0.5;
    const Vec3 b(5 * std::sin(0.7 * x) + 3 * std::cos(0.4 * y) + noise(rng),
                 19.5 + 4 * std::cos(0.5 * x + 0.3 * y) + noise(rng),
                 -44.6 + 6 * std::sin(0.3 * x - 0.6 * y) + noise(rng));
    db.add({x, y}, -1, compute_components(b));
  }
  return db;
}

ComponentValues query() { return compute_components(Vec3(2.0, 21.0, -40.0)); }

void BM_Localize(benchmark::State& state, ComponentSet set) {
  const FingerprintDb db = make_db(static_cast<size_t>(state.range(0)));
  LocalizerParams p;
  p.model.components = set;
  Localizer loc(db, p);
  const ComponentValues z = query();
  for (auto _ : state) benchmark::DoNotOptimize(loc.locate(z));
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK_CAPTURE(BM_Localize, F, ComponentSet::F)->Arg(1000)->Arg(10000)->Arg(100000)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Localize, XYZ, ComponentSet::XYZ)->Arg(1000)->Arg(10000)->Arg(100000)->Unit(benchmark::kMicrosecond);

// Baseline: Algorithm 1 as printed (with the kernel corrected): w = prod exp(...), then eq. (8).
void BM_NaiveXyz10k(benchmark::State& state) {
  const FingerprintDb db = make_db(10000);
  const ComponentValues z = query();
  const double s2 = 2 * 2.0 * 2.0;
  for (auto _ : state) {
    double sw = 0, sx = 0, sy = 0;
    for (size_t i = 0; i < db.size(); ++i) {
      double w = 1;
      for (Component c : {Component::Xs, Component::Ys, Component::Zs}) {
        const double d = value(z, c) - db.value(i, c);
        w *= std::exp(-d * d / s2);
      }
      sw += w;
      sx += w * db.x(i);
      sy += w * db.y(i);
    }
    benchmark::DoNotOptimize(sx / sw + sy / sw);
  }
}
BENCHMARK(BM_NaiveXyz10k)->Unit(benchmark::kMicrosecond);

void BM_LeaveOneOut(benchmark::State& state, ComponentSet set) {
  const FingerprintDb db = make_db(static_cast<size_t>(state.range(0)));
  LocalizerParams p;
  p.model.components = set;
  for (auto _ : state) benchmark::DoNotOptimize(evaluate_fingerprints(db, p, Protocol::LeaveOneOut, false));
}
BENCHMARK_CAPTURE(BM_LeaveOneOut, XYZ, ComponentSet::XYZ)->Arg(10000)->Unit(benchmark::kMillisecond)->Iterations(2);
BENCHMARK_CAPTURE(BM_LeaveOneOut, F, ComponentSet::F)->Arg(10000)->Unit(benchmark::kMillisecond)->Iterations(2);

}  // namespace

BENCHMARK_MAIN();
