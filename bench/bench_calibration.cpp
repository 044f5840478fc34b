// Calibration speed: the full 10-parameter ellipsoid fit with its Levenberg-Marquardt refinement on
// 1,000 samples (target: under 1 ms), with the sphere fit and the whole auto calibration beside it.
#include <benchmark/benchmark.h>

#include "calibration/calibrator.h"
#include "calibration/ellipsoid_fit.h"
#include "calibration/sphere_fit.h"
#include "calibration/synthetic_rotation.h"

using namespace lodestone;

namespace {

std::vector<Vec3> rotation_points(int n) {
  SyntheticSensor s;
  s.offset = kShimmerOffsetUt;
  s.soft_iron << 1.10, 0.06, -0.04, 0.06, 0.93, 0.05, -0.04, 0.05, 0.98;
  RotationOptions o;
  o.samples = n;
  o.seed = 42;
  std::vector<Vec3> p;
  for (const auto& r : synthetic_rotation(s, o)) p.push_back(r.mag);
  return p;
}

void BM_Ellipsoid10(benchmark::State& state) {
  const auto pts = rotation_points(static_cast<int>(state.range(0)));
  int iterations = 0;
  for (auto _ : state) {
    const FitResult f = fit_ellipsoid(pts);
    iterations = f.lm_iterations;
    benchmark::DoNotOptimize(f.calibration.offset);
  }
  state.counters["lm_iterations"] = iterations;
}
BENCHMARK(BM_Ellipsoid10)->Arg(1000)->Arg(650)->Unit(benchmark::kMicrosecond);

void BM_Ellipsoid10AlgebraicOnly(benchmark::State& state) {
  const auto pts = rotation_points(1000);
  FitOptions o;
  o.refine = false;
  for (auto _ : state) benchmark::DoNotOptimize(fit_ellipsoid(pts, o).calibration.offset);
}
BENCHMARK(BM_Ellipsoid10AlgebraicOnly)->Unit(benchmark::kMicrosecond);

void BM_Sphere4(benchmark::State& state) {
  const auto pts = rotation_points(1000);
  for (auto _ : state) benchmark::DoNotOptimize(fit_sphere(pts).calibration.offset);
}
BENCHMARK(BM_Sphere4)->Unit(benchmark::kMicrosecond);

void BM_CalibrateAuto(benchmark::State& state) {
  const auto pts = rotation_points(1000);
  for (auto _ : state) benchmark::DoNotOptimize(calibrate(std::span<const Vec3>(pts)).calibration.offset);
}
BENCHMARK(BM_CalibrateAuto)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
