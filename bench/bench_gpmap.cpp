// GP field maps: fit (hyper-parameters, cross-validation, calibration) and predict 10^4 and 10^5
// readings; a 200 x 200 raster of mean and sd from a fitted map; BM_ExactGp2000, the dense GP
// on 2,000 readings (factor and 1,000 predictions with sd), the same-run baseline for ratios; and
// the survey plan of a site with 1,000 fingerprints in 2,000 walkable cells, from cached
// hyper-parameters (what the GUI does after every capture) and with the fit.
// Targets: 10^4 readings under 1 s, 10^5 under 10 s, the raster under 50 ms, the plan from cached
// hyper-parameters well under 1 s, one core.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "gpmap/gp_exact.h"
#include "gpmap/gp_fit.h"
#include "gpmap/gp_map.h"
#include "gpmap/gp_site_map.h"
#include "gpmap/survey_plan.h"

using namespace lodestone;

namespace {

// A surveyor's lawnmower walk: lines 1 m apart, a reading every 0.1 m, over a square floor sized
// for n readings; the field varies on 1-3 m scales (steel in the floor) with 0.5 uT sensor noise.
GpInput walk_readings(size_t n) {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> noise(0.0, 0.5);
  const double side = std::sqrt(static_cast<double>(n) * 0.1);
  GpInput in;
  for (size_t i = 0; i < n; ++i) {
    const double along = 0.1 * static_cast<double>(i);
    const double line = std::floor(along / side);
    const double u = along - line * side;
    const double x = static_cast<int>(line) % 2 == 0 ? u : side - u, y = line;
    const double f = 48 + 4 * std::sin(0.9 * x) * std::cos(1.3 * y) + 2 * std::sin(0.35 * x + 0.6 * y);
    in.obs.push_back({x, y, f + noise(rng), 0.0, 0, 0.1 * static_cast<double>(i)});
  }
  return in;
}

std::vector<Point2> grid(const Bounds& b, int n) {
  std::vector<Point2> pts;
  for (int r = 0; r < n; ++r)
    for (int c = 0; c < n; ++c)
      pts.push_back({b.min_x + (c + 0.5) * b.width() / n, b.min_y + (r + 0.5) * b.height() / n});
  return pts;
}

void BM_FitAndPredict(benchmark::State& state) {
  const GpInput in = walk_readings(static_cast<size_t>(state.range(0)));
  std::vector<Point2> at;
  for (const auto& o : in.obs) at.push_back({o.x, o.y});
  for (auto _ : state) {
    const GpFit fit = fit_gp(in);
    const GpFieldMap map(in, fit.hyper);
    benchmark::DoNotOptimize(map.predict_many(at));
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_FitAndPredict)->Arg(10000)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_FitAndPredict)->Arg(100000)->Unit(benchmark::kMillisecond)->Iterations(1);

void BM_Raster200(benchmark::State& state) {
  const GpInput in = walk_readings(10000);
  const GpFieldMap map(in, fit_gp(in).hyper);
  const std::vector<Point2> pts = grid(map.data_bounds(), 200);
  for (auto _ : state) benchmark::DoNotOptimize(map.predict_many(pts));
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(pts.size()));
}
BENCHMARK(BM_Raster200)->Unit(benchmark::kMillisecond);

// The same raster from a Matern 3/2 map, whose short-range residual GP (the part of the spectrum
// the basis leaves out) costs a neighbour search and a small kriging solve per point.
void BM_Raster200Matern(benchmark::State& state) {
  const GpInput in = walk_readings(10000);
  GpFitOptions opt;
  opt.kernels = {GpKernel::Matern32};
  const GpFieldMap map(in, fit_gp(in, opt).hyper);
  const std::vector<Point2> pts = grid(map.data_bounds(), 200);
  for (auto _ : state) benchmark::DoNotOptimize(map.predict_many(pts));
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(pts.size()));
}
BENCHMARK(BM_Raster200Matern)->Unit(benchmark::kMillisecond);

// The baseline: the same model as a dense GP. Its O(n^3) factor and O(n^2) sd per point are why
// the map is tiled.
void BM_ExactGp2000(benchmark::State& state) {
  const GpInput in = walk_readings(2000);
  GpHyper h;
  h.kernel = GpKernel::Matern32;
  h.mean_ut = 48;
  h.signal_sd_ut = 3;
  h.length_scale_m = 1.5;
  h.noise_sd_ut = 0.5;
  Bounds b;
  for (const auto& o : in.obs) b.extend({o.x, o.y});
  const std::vector<Point2> pts = grid(b, 32);
  for (auto _ : state) {
    const ExactGp gp(in.obs, h);
    for (const auto& p : pts) benchmark::DoNotOptimize(gp.predict(p.x, p.y));
  }
}
BENCHMARK(BM_ExactGp2000)->Unit(benchmark::kMillisecond);

void BM_Map2000(benchmark::State& state) {
  const GpInput in = walk_readings(2000);
  GpHyper h;
  h.kernel = GpKernel::Matern32;
  h.mean_ut = 48;
  h.signal_sd_ut = 3;
  h.length_scale_m = 1.5;
  h.noise_sd_ut = 0.5;
  Bounds b;
  for (const auto& o : in.obs) b.extend({o.x, o.y});
  const std::vector<Point2> pts = grid(b, 32);
  for (auto _ : state) {
    const GpFieldMap map(in, h);
    benchmark::DoNotOptimize(map.predict_many(pts));
  }
}
BENCHMARK(BM_Map2000)->Unit(benchmark::kMillisecond);

// A 50 x 40 m hall (2,000 cells of 1 m) with fingerprints in 1,000 random cells: each the mean of
// 100 samples of the same smooth field as walk_readings, 0.5 uT sensor noise.
SiteData half_surveyed_hall() {
  SiteData sd;
  sd.site.name = "Hall";
  sd.site.rooms = {Room{"Hall", {{0, 0}, {50, 0}, {50, 40}, {0, 40}}}};
  std::vector<Point2> cells;
  for (int j = 0; j < 40; ++j)
    for (int i = 0; i < 50; ++i) cells.push_back({i + 0.5, j + 0.5});
  std::mt19937_64 rng(11);
  std::shuffle(cells.begin(), cells.end(), rng);
  std::normal_distribution<double> noise(0.0, 0.05);   // 0.5 uT over sqrt(100) samples
  for (size_t k = 0; k < 1000; ++k) {
    const double x = cells[k].x, y = cells[k].y;
    Fingerprint fp;
    fp.position = cells[k];
    fp.mean.fill(std::nan(""));
    fp.stddev.fill(std::nan(""));
    fp.mean[static_cast<int>(Component::F)] =
        48 + 4 * std::sin(0.9 * x) * std::cos(1.3 * y) + 2 * std::sin(0.35 * x + 0.6 * y) + noise(rng);
    fp.stddev[static_cast<int>(Component::F)] = 0.5;
    fp.sample_count = 100;
    fp.timestamp = static_cast<double>(k);
    sd.fingerprints.push_back(fp);
  }
  return sd;
}

// The GUI's path after a capture when the fit is cached: the map from known hyper-parameters,
// then the plan (coverage of 2,000 cells and 5 suggestions).
void BM_SurveyPlanCachedHyper1000(benchmark::State& state) {
  const SiteData sd = half_surveyed_hall();
  const GpHyper cached = build_site_gp_map(sd, Component::F).fit.hyper;
  for (auto _ : state) {
    const SiteGpMap m = build_site_gp_map(sd, Component::F, &cached);
    benchmark::DoNotOptimize(plan_survey(sd, &m.map, {}));
  }
}
BENCHMARK(BM_SurveyPlanCachedHyper1000)->Unit(benchmark::kMillisecond);

// The same with the hyper-parameter fit, as survey-plan runs it.
void BM_FitAndSurveyPlan1000(benchmark::State& state) {
  const SiteData sd = half_surveyed_hall();
  for (auto _ : state) {
    const SiteGpMap m = build_site_gp_map(sd, Component::F);
    benchmark::DoNotOptimize(plan_survey(sd, &m.map, {}));
  }
}
BENCHMARK(BM_FitAndSurveyPlan1000)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace

BENCHMARK_MAIN();
