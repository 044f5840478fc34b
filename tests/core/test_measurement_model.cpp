// Algorithm 1 and the localizers: hand-solved databases and invariants under absurd input.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "fingerprint/localizer.h"

using namespace lodestone;

namespace {
ComponentValues reading(double x, double y, double z) { return compute_components(Vec3(x, y, z)); }
ComponentValues with_f(double f) {
  ComponentValues v = reading(0, 0, f);
  return v;
}
}  // namespace

TEST(MeasurementModel, TwoCellsSolvedByHand) {
  FingerprintDb db;
  db.add({0, 0}, -1, with_f(50));
  db.add({4, 0}, -1, with_f(54));
  Localizer loc(db, {});  // F, sigma 2 uT, equation (8)
  const Estimate e = loc.locate(with_f(51));
  // l = -(1)^2/8 and -(3)^2/8 -> weights 1/(1+e^-1) and e^-1/(1+e^-1).
  const double w2 = std::exp(-1.0) / (1 + std::exp(-1.0));
  EXPECT_NEAR(loc.last_weights()[0], 1 - w2, 1e-12);
  EXPECT_NEAR(loc.last_weights()[1], w2, 1e-12);
  EXPECT_NEAR(e.position.x, 4 * w2, 1e-12);
  EXPECT_NEAR(e.position.y, 0.0, 1e-12);
  EXPECT_EQ(e.map_index, 0u);
}

TEST(MeasurementModel, ThreeCellsThreeComponentsSolvedByHand) {
  FingerprintDb db;
  db.add({0, 0}, -1, reading(10, 0, 0));
  db.add({2, 0}, -1, reading(12, 0, 0));
  db.add({0, 2}, -1, reading(10, 2, 0));
  LocalizerParams p;
  p.model.components = ComponentSet::XYZ;
  p.model.sigma_ut = 1.0;
  Localizer loc(db, p);
  const Estimate e = loc.locate(reading(11, 0, 0));
  // Squared distances 1, 1, 5 -> weights proportional to 1, 1, e^-2.
  const double s = 2 + std::exp(-2.0);
  EXPECT_NEAR(e.position.x, 2.0 / s, 1e-12);
  EXPECT_NEAR(e.position.y, 2.0 * std::exp(-2.0) / s, 1e-12);
}

TEST(MeasurementModel, KernelIsSymmetricAndPeaksAtTheMatch) {
  // The printed equation (6) lacks the square and the minus; a correct kernel gives equal weights
  // to readings equally far above and below a fingerprint.
  FingerprintDb db;
  db.add({0, 0}, -1, with_f(45));
  db.add({1, 0}, -1, with_f(50));
  db.add({2, 0}, -1, with_f(55));
  Localizer loc(db, {});
  loc.locate(with_f(50));
  EXPECT_NEAR(loc.last_weights()[0], loc.last_weights()[2], 1e-15);
  EXPECT_GT(loc.last_weights()[1], loc.last_weights()[0]);
}

TEST(MeasurementModel, MethodsMapAndKBest) {
  FingerprintDb db;
  for (int i = 0; i < 10; ++i) db.add({static_cast<double>(i), 0}, -1, with_f(40 + i));
  LocalizerParams p;
  p.method = EstimateMethod::Map;
  EXPECT_DOUBLE_EQ(Localizer(db, p).locate(with_f(46.2)).position.x, 6.0);
  p.method = EstimateMethod::KBest;
  p.k = 3;
  const double x = Localizer(db, p).locate(with_f(46.0)).position.x;
  EXPECT_NEAR(x, 6.0, 1e-9);  // symmetric neighbours 5 and 7
}

TEST(MeasurementModel, RoomRestrictionAndExclusion) {
  FingerprintDb db;
  db.add({0, 0}, 0, with_f(50));
  db.add({10, 0}, 1, with_f(50.1));
  db.add({11, 0}, 1, with_f(60));
  Localizer loc(db, {});
  EXPECT_EQ(loc.locate(with_f(50), std::nullopt, 1).map_index, 1u);
  EXPECT_EQ(loc.locate(with_f(50), std::optional<size_t>(0)).map_index, 1u);
  EXPECT_EQ(loc.last_weights()[0], 0.0);
}

TEST(MeasurementModel, InvariantsOnRandomAndAbsurdInput) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> pos(0, 20), fld(-60, 60);
  FingerprintDb db;
  for (int i = 0; i < 500; ++i) db.add({pos(rng), pos(rng)}, -1, reading(fld(rng), fld(rng), fld(rng)));
  for (auto set : {ComponentSet::F, ComponentSet::HZ, ComponentSet::XYZ}) {
    LocalizerParams p;
    p.model.components = set;
    Localizer loc(db, p);
    for (double scale : {1.0, 1e3, 1e6, -1e6}) {
      const Estimate e = loc.locate(reading(scale * 0.3, scale * 0.5, scale));
      double sum = 0;
      for (double w : loc.last_weights()) {
        ASSERT_GE(w, 0.0);
        ASSERT_LE(w, 1.0);
        sum += w;
      }
      EXPECT_NEAR(sum, 1.0, 1e-9);
      EXPECT_TRUE(std::isfinite(e.position.x) && std::isfinite(e.position.y));
      EXPECT_GE(e.position.x, 0.0);
      EXPECT_LE(e.position.x, 20.0);
      EXPECT_GE(e.position.y, 0.0);
      EXPECT_LE(e.position.y, 20.0);
    }
  }
}

TEST(MeasurementModel, ErrorsInsteadOfNaN) {
  FingerprintDb empty;
  EXPECT_THROW(Localizer(empty, {}).locate(with_f(50)), std::invalid_argument);
  FingerprintDb db;
  db.add({0, 0}, -1, with_f(50));
  Localizer loc(db, {});
  ComponentValues bad = with_f(50);
  bad[static_cast<int>(Component::F)] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(loc.locate(bad), std::invalid_argument);
  LocalizerParams p;
  p.model.sigma_ut = 0;
  EXPECT_THROW(Localizer(db, p), std::invalid_argument);
  // H/Z without gravity falls back to H' and Z'.
  p = {};
  p.model.components = ComponentSet::HZ;
  EXPECT_EQ(Localizer(db, p).model().components()[0], Component::Hs);
}
