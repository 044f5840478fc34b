// RatSLAM speed on the square-loop stream (laps of 4 x [200 steps at 0.5 m/s, 10 turning steps
// of 90 deg at 0.25 m/s], dt 0.2 s, gyro x 1.05, one template id per metre) at 37 x 37 x 36 cells.
// Target: >= 10,000 pose-cell steps/s (the reference runs ~1,000). Baselines measured in the same
// run: one step of the dense textbook convolution, and one of OpenRatSLAM's sparse 3-D scatter.
#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>

#include "ratslam/naive_pose_cells.h"
#include "ratslam/ratslam.h"

using namespace lodestone;

namespace {

struct LoopStep {
  double v, w;
  std::size_t id;
};

std::vector<LoopStep> square_loop(std::size_t steps) {
  std::vector<LoopStep> out;
  const double dt = 0.2, lap = 4 * (200 * 0.5 * dt + 10 * 0.25 * dt);
  double arc = 0;
  while (out.size() < steps)
    for (int side = 0; side < 4 && out.size() < steps; ++side)
      for (int i = 0; i < 210 && out.size() < steps; ++i) {
        const bool turning = i >= 200;
        const double v = turning ? 0.25 : 0.5;
        const double w = turning ? 1.05 * (std::numbers::pi / 2) / (10 * dt) : 0.0;
        out.push_back({v, w, static_cast<std::size_t>(std::floor(std::fmod(arc, lap)))});
        arc += v * dt;
      }
  return out;
}

PoseCellParams bench_params() {
  PoseCellParams p;  // 37 x 37 x 36 (Table XII, OpenRatSLAM)
  p.cell_size_m = 1.0;  // OpenRatSLAM's default: a 20 m side is 20 cells
  return p;
}

constexpr std::size_t kSteps = 10000;

// The pose cell network alone: view-template message, then the step, 10,000 times.
void BM_PoseCellsSquareLoop(benchmark::State& state) {
  const std::vector<LoopStep> loop = square_loop(kSteps);
  std::size_t active = 0;
  for (auto _ : state) {
    PoseCellNetwork pc(bench_params());
    for (const LoopStep& s : loop) {
      pc.on_view_template(s.id, 0.0);
      pc.on_odo(s.v, s.w, 0.2);
    }
    active = pc.active_cells();
    benchmark::DoNotOptimize(pc.best());
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * kSteps));
  state.counters["steps_per_s"] = benchmark::Counter(double(state.iterations() * kSteps), benchmark::Counter::kIsRate);
  state.counters["active_cells_end"] = double(active);
}
BENCHMARK(BM_PoseCellsSquareLoop)->Unit(benchmark::kMillisecond);

// The whole loop (pose cells, experience map with relaxation after every action).
void BM_RatSlamSquareLoop(benchmark::State& state) {
  const std::vector<LoopStep> loop = square_loop(kSteps);
  std::vector<std::optional<StreamView>> views;
  for (const LoopStep& s : loop) views.push_back(StreamView{s.id, 0.0});
  RatSlamParams p;
  p.pose_cells = bench_params();
  std::size_t experiences = 0;
  for (auto _ : state) {
    RatSlam slam(p, std::make_unique<TemplateStreamLocalView>(views));
    for (const LoopStep& s : loop) slam.step({0.2, s.v * 0.2, 0.0, s.w * 0.2}, nullptr, 0.0);
    experiences = slam.experience_map().experiences().size();
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * kSteps));
  state.counters["steps_per_s"] = benchmark::Counter(double(state.iterations() * kSteps), benchmark::Counter::kIsRate);
  state.counters["experiences"] = double(experiences);
}
BENCHMARK(BM_RatSlamSquareLoop)->Unit(benchmark::kMillisecond);

// Baselines: one step from a settled packet halfway along the first side.
void BM_NaiveStep(benchmark::State& state, NaivePoseCells::Mode mode) {
  NaivePoseCells pc(bench_params(), mode);
  for (int i = 0; i < 20; ++i) pc.step(0.1, 0.0, 0.0);
  for (auto _ : state) {
    pc.step(0.1, 0.0, 0.0);
    benchmark::DoNotOptimize(pc.cells().data());
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()));
  state.counters["steps_per_s"] = benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK_CAPTURE(BM_NaiveStep, dense_gather, NaivePoseCells::Mode::DenseGather)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_NaiveStep, reference_scatter, NaivePoseCells::Mode::SparseScatter)->Unit(benchmark::kMillisecond);

// The same single step with PoseCellNetwork, for a like-for-like ratio.
void BM_PoseCellsStep(benchmark::State& state) {
  PoseCellNetwork pc(bench_params());
  for (int i = 0; i < 20; ++i) pc.step(0.1, 0.0, 0.0);
  for (auto _ : state) {
    pc.step(0.1, 0.0, 0.0);
    benchmark::DoNotOptimize(pc.best());
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()));
  state.counters["steps_per_s"] = benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_PoseCellsStep)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
