// Pose cell network: invariants (unit mass), path integration along any heading with wrapping,
// rotation, injection and active decay, and equality with the dense transcription of the equations.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "ratslam/naive_pose_cells.h"
#include "ratslam/pose_cell_network.h"

using namespace lodestone;

namespace {

constexpr double kPi = std::numbers::pi;

double ring(double a, double b, int dim) {
  double d = std::fmod(a - b, double(dim));
  if (d > dim / 2.0) d -= dim;
  if (d < -dim / 2.0) d += dim;
  return d;
}

PoseCellParams unit_cells() {
  PoseCellParams p;
  p.cell_size_m = 1.0;
  return p;
}

// Turns the packet to theta layer k and lets it settle.
void face_layer(PoseCellNetwork& n, int k) {
  const int dth = n.params().dim_th;
  n.step(0, 0, (k - dth / 2) * 2 * kPi / dth);
  for (int i = 0; i < 20; ++i) n.step(0, 0, 0);
}

}  // namespace

TEST(PoseCellNetwork, StartsAsOneCellAtTheCentre) {
  PoseCellNetwork n(PoseCellParams{});
  EXPECT_EQ(n.active_cells(), 1u);
  EXPECT_DOUBLE_EQ(n.activity(18, 18, 18), 1.0);
  EXPECT_EQ(n.best(), (PoseCellPose{18, 18, 18}));
}

TEST(PoseCellNetwork, UnitMassAfterEveryStep) {
  PoseCellNetwork n(PoseCellParams{});
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int k = 0; k < 400; ++k) {
    if (k % 5 == 0) n.inject({18 + 15 * u(rng), 18 + 15 * u(rng), 18 + 17 * u(rng)}, 0.1);
    n.step(0.8 * u(rng), 0.3 * u(rng), 0.4 * u(rng));
    ASSERT_NEAR(n.total_mass(), 1.0, 1e-12) << "step " << k;
    n.for_each_active([&](int, int, int, double v) { ASSERT_GE(v, 0.0); });
  }
  EXPECT_EQ(n.counters().recoveries, 0u);
}

// The sparse, separable implementation against the dense transcription (full 3-D kernels,
// scattered from every non-zero cell): multiple packets, wrap-around, lateral motion, fast turns.
TEST(PoseCellNetwork, EqualsTheDenseEquations) {
  PoseCellParams p;
  p.dim_xy = 15;  // small enough that the convolution boxes fold over the wrap
  p.dim_th = 12;
  p.cell_size_m = 0.5;
  PoseCellNetwork net(p);
  NaivePoseCells naive(p, NaivePoseCells::Mode::SparseScatter);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  double worst = 0;
  for (int s = 0; s < 120; ++s) {
    if (s % 7 == 0) {
      const PoseCellPose at{7 + 7 * u(rng), 7 + 7 * u(rng), 6 + 6 * u(rng)};
      net.inject(at, 0.05);
      naive.inject(at, 0.05);
    }
    const double f = 0.6 * u(rng), l = 0.2 * u(rng), th = 0.6 * u(rng);
    net.step(f, l, th);
    naive.step(f, l, th);
    for (int t = 0; t < p.dim_th; ++t)
      for (int y = 0; y < p.dim_xy; ++y)
        for (int x = 0; x < p.dim_xy; ++x) worst = std::max(worst, std::abs(net.activity(x, y, t) - naive.at(x, y, t)));
  }
  EXPECT_LT(worst, 1e-13);
}

TEST(PoseCellNetwork, DenseGatherAndSparseScatterBaselinesAgree) {
  PoseCellParams p;
  p.dim_xy = 11;
  p.dim_th = 10;
  NaivePoseCells a(p, NaivePoseCells::Mode::DenseGather), b(p, NaivePoseCells::Mode::SparseScatter);
  for (int s = 0; s < 5; ++s) {
    a.step(0.3, 0.1, 0.2);
    b.step(0.3, 0.1, 0.2);
  }
  for (size_t c = 0; c < a.cells().size(); ++c) ASSERT_NEAR(a.cells()[c], b.cells()[c], 1e-14);
}

// The packet advances v*dt/cell_size cells per step along the direction of its theta layer,
// forwards or backwards, and wraps around the network. The attractor pins a packet slightly to
// the lattice (it lags by about 1 % at half a cell per step), hence the 4 % tolerance.
TEST(PoseCellNetwork, PacketMovesAlongItsHeadingAndWraps) {
  struct Case {
    int layer;
    double v;
  };
  for (const Case c : {Case{0, 0.5}, Case{9, 0.5}, Case{18, 0.5}, Case{27, 0.5}, Case{9, -0.5}, Case{4, 0.5}}) {
    PoseCellNetwork n(unit_cells());
    face_layer(n, c.layer);
    const PoseCellPose start = n.best();
    const double heading = start.th * 2 * kPi / 36;
    ASSERT_NEAR(start.th, c.layer, 1e-6);
    const int steps = 60;  // 30 cells: crosses the wrap of the 37-cell network
    const double dt = 0.2, speed = c.v / dt;  // v*dt/cell_size = c.v cells per step
    double ux = 0, uy = 0;
    PoseCellPose prev = start;
    for (int i = 0; i < steps; ++i) {
      n.on_odo(speed, 0, dt);
      ux += ring(n.best().x, prev.x, 37);
      uy += ring(n.best().y, prev.y, 37);
      prev = n.best();
    }
    const double along = ux * std::cos(heading) + uy * std::sin(heading);
    const double across = -ux * std::sin(heading) + uy * std::cos(heading);
    const double expected = c.v * steps;
    EXPECT_NEAR(along, expected, 0.04 * std::abs(expected)) << "layer " << c.layer << " v " << c.v;
    EXPECT_NEAR(across, 0.0, c.layer % 9 == 0 ? 1e-9 : 0.06 * std::abs(expected)) << "layer " << c.layer;
    // The wrapped position agrees with the unwrapped displacement.
    EXPECT_NEAR(ring(n.best().x, start.x + ux, 37), 0.0, 1e-9);
    EXPECT_NEAR(ring(n.best().y, start.y + uy, 37), 0.0, 1e-9);
  }
}

TEST(PoseCellNetwork, LateralMotionMovesAcrossTheHeading) {
  PoseCellNetwork n(unit_cells());
  face_layer(n, 0);  // heading +x: lateral (left) is +y
  const PoseCellPose start = n.best();
  for (int i = 0; i < 20; ++i) n.step(0.0, 0.5, 0.0);
  EXPECT_NEAR(ring(n.best().y, start.y, 37), 10.0, 0.4);
  EXPECT_NEAR(ring(n.best().x, start.x, 37), 0.0, 1e-9);
}

TEST(PoseCellNetwork, RotationMovesThePacketInTheta) {
  PoseCellNetwork n(unit_cells());
  const double cell = 2 * kPi / 36;
  for (int i = 0; i < 20; ++i) n.step(0, 0, 0);
  // Half a theta cell per step for 20 steps: 10 cells counter-clockwise, then back and 5 more.
  for (int i = 0; i < 20; ++i) n.step(0, 0, 0.5 * cell);
  EXPECT_NEAR(ring(n.best().th, 18, 36), 10.0, 0.4);
  for (int i = 0; i < 30; ++i) n.step(0, 0, -0.5 * cell);
  EXPECT_NEAR(ring(n.best().th, 18, 36), -5.0, 0.4);
  // Rotation does not move the packet in x, y.
  EXPECT_NEAR(n.best().x, 18.0, 1e-9);
  EXPECT_NEAR(n.best().y, 18.0, 1e-9);
  // A whole number of cells in one step is an exact shift.
  const double before = n.best().th;
  n.step(0, 0, 3 * cell);
  EXPECT_NEAR(ring(n.best().th, before, 36), 3.0, 0.05);
}

TEST(PoseCellNetwork, WarnsWhenAStepMovesMoreThanOneCell) {
  PoseCellNetwork n(unit_cells());
  n.step(0.9, 0, 0);
  EXPECT_FALSE(n.last_step_fast());
  n.step(1.5, 0, 0);
  EXPECT_TRUE(n.last_step_fast());
  n.step(0, 0, 0.3);  // 1.7 theta cells
  EXPECT_TRUE(n.last_step_fast());
  EXPECT_EQ(n.counters().fast_steps, 2u);
  EXPECT_NEAR(n.total_mass(), 1.0, 1e-12);  // still conserved
}

TEST(PoseCellNetwork, RecoversWhenAllActivityIsInhibited) {
  PoseCellParams p;
  p.global_inhib = 0.5;  // more than any cell can hold after spreading
  PoseCellNetwork n(p);
  n.step(0, 0, 0);
  EXPECT_TRUE(n.last_step_recovered());
  EXPECT_EQ(n.counters().recoveries, 1u);
  EXPECT_NEAR(n.total_mass(), 1.0, 1e-12);
  EXPECT_LT(n.distance_cells(n.best(), {18, 18, 18}), 1e-9);  // re-seeded at the last estimate
}

TEST(PoseCellNetwork, RejectsNonFiniteOdometry) {
  PoseCellNetwork n(PoseCellParams{});
  EXPECT_THROW(n.step(std::nan(""), 0, 0), std::invalid_argument);
  EXPECT_THROW(n.on_view_template(0, INFINITY), std::invalid_argument);
}

TEST(PoseCellNetwork, NewTemplateRemembersThePoseAndDoesNotInject) {
  PoseCellNetwork n(unit_cells());
  for (int i = 0; i < 4; ++i) n.step(0.5, 0, 0);
  const PoseCellPose here = n.best();
  EXPECT_FALSE(n.on_view_template(0, 0.0));
  ASSERT_TRUE(n.template_pose(0));
  EXPECT_EQ(*n.template_pose(0), here);
  EXPECT_FALSE(n.template_pose(1));
  EXPECT_EQ(n.counters().injections, 0u);
}

// Lay down templates 0..39 along a line, leave, then re-observe them in order while the
// odometry carries the packet along a parallel line far away: the estimate must move to the
// remembered line (the paper's "sequence of familiar scenes" creating a winning packet).
TEST(PoseCellNetwork, InjectionAfterASequenceOfMatchesMovesTheEstimate) {
  PoseCellNetwork n(unit_cells());
  const double v = 0.25;  // cells per step
  std::vector<PoseCellPose> remembered;
  std::size_t id = 0;
  for (int s = 0; s < 40; ++s) {
    n.on_view_template(id++, 0);
    n.step(v, 0, 0);
    remembered.push_back(n.best());
  }
  for (int s = 0; s < 40; ++s) {  // 10 cells further on, with new templates
    n.on_view_template(id++, 0);
    n.step(v, 0, 0);
  }
  // Drive the same distance again, this time seeing the first line's templates.
  for (int s = 0; s < 40; ++s) {
    n.on_view_template(static_cast<std::size_t>(s), 0);
    n.step(v, 0, 0);
  }
  EXPECT_GT(n.counters().injections, 30u);
  EXPECT_LT(n.distance_cells(n.best(), remembered.back()), 0.5);
  // Without injection energy the packet would be 10 cells away.
  PoseCellParams quiet = unit_cells();
  quiet.vt_inject_energy = 0;
  PoseCellNetwork m(quiet);
  id = 0;
  for (int s = 0; s < 80; ++s) {
    m.on_view_template(id++, 0);
    m.step(v, 0, 0);
  }
  for (int s = 0; s < 40; ++s) {
    m.on_view_template(static_cast<std::size_t>(s), 0);
    m.step(v, 0, 0);
  }
  EXPECT_GT(m.distance_cells(m.best(), remembered.back()), 8.0);
}

// A robot standing still while one old template matches for a long time: the active decay
// silences the template after a couple of injections, so the packet stays where it is. Without
// the decay (vt_active_decay 0) the same run drags the packet onto the template's pose.
TEST(PoseCellNetwork, LongRunOfOneTemplateDoesNotDragThePacket) {
  auto run = [](double active_decay) {
    PoseCellParams p = unit_cells();
    p.vt_active_decay = active_decay;
    PoseCellNetwork n(p);
    for (int s = 0; s < 40; ++s) {
      n.on_view_template(static_cast<std::size_t>(s), 0);
      n.step(0.25, 0, 0);
    }
    const PoseCellPose here = n.best();
    for (int s = 0; s < 300; ++s) {
      n.on_view_template(0, 0);
      n.step(0, 0, 0);
    }
    return std::pair{here, n};
  };
  const auto [here, decayed] = run(1.0);
  EXPECT_LT(decayed.distance_cells(decayed.best(), here), 0.5);
  EXPECT_LE(decayed.counters().injections, 3u);
  const auto [here0, dragged] = run(0.0);
  EXPECT_LT(dragged.distance_cells(dragged.best(), *dragged.template_pose(0)), 0.5);
  EXPECT_GT(dragged.distance_cells(here0, *dragged.template_pose(0)), 5.0);
}

TEST(PoseCellNetwork, RecentTemplatesDoNotInject) {
  PoseCellParams p = unit_cells();
  p.vt_inject_min_age = 3;
  PoseCellNetwork n(p);
  n.on_view_template(0, 0);
  n.step(0.5, 0, 0);
  n.on_view_template(1, 0);
  n.step(0.5, 0, 0);
  EXPECT_FALSE(n.on_view_template(0, 0));  // only one template is younger
  n.on_view_template(2, 0);
  n.on_view_template(3, 0);
  EXPECT_TRUE(n.on_view_template(0, 0));   // three are younger now
  EXPECT_FALSE(n.on_view_template(3, 0));  // the newest never
}

TEST(PoseCellNetwork, RelativeAngleTurnsTheInjection) {
  PoseCellParams p = unit_cells();
  p.vt_inject_min_age = 0;
  p.vt_inject_energy = 1.0;
  PoseCellNetwork n(p);
  n.on_view_template(0, 0);  // remembered at theta 18
  n.on_view_template(1, 0);
  ASSERT_TRUE(n.on_view_template(0, 4 * 2 * kPi / 36));
  EXPECT_GT(n.activity(18, 18, 22), 0.5);  // energy went to theta 18 + 4
}

TEST(PoseCellNetwork, XyProjectionSumsOverTheta) {
  PoseCellNetwork n(PoseCellParams{});
  for (int i = 0; i < 5; ++i) n.step(0.2, 0, 0.05);
  const std::vector<double> m = n.xy_projection();
  ASSERT_EQ(m.size(), 37u * 37u);
  double s = 0;
  for (double v : m) s += v;
  EXPECT_NEAR(s, 1.0, 1e-12);
}
