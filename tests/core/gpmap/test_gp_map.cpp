// The tiled reduced-rank GP map agrees with the exact GP it approximates (mean, sd and the mean's
// gradient; the Matern without a variance floor near data), says the prior far from data, adds a
// reading's position error where the field is steep, is calibrated by a factor that shrinks as well
// as grows, and refuses input no map can be made from.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include <gtest/gtest.h>

#include "gpmap/gp_exact.h"
#include "gpmap/gp_fit.h"
#include "gpmap/gp_map.h"
#include "gpmap/gp_raster.h"

namespace lodestone {
namespace {

// A smooth synthetic field sampled at random points over a 6 x 4 m floor, with white noise.
GpInput synthetic(int n, unsigned seed, double noise = 0.3) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> ux(0, 6), uy(0, 4);
  std::normal_distribution<double> e(0, noise);
  GpInput in;
  for (int i = 0; i < n; ++i) {
    const double x = ux(rng), y = uy(rng);
    const double f = 48 + 3 * std::sin(1.3 * x) * std::cos(0.9 * y) + 1.5 * std::sin(0.4 * x + 2.1 * y);
    in.obs.push_back({x, y, f + e(rng), 0.0, 0, static_cast<double>(i)});
  }
  return in;
}

GpHyper hyper(GpKernel k) {
  GpHyper h;
  h.kernel = k;
  h.mean_ut = 48;
  h.signal_sd_ut = 2.5;
  h.length_scale_m = 0.9;
  h.noise_sd_ut = 0.3;
  return h;
}

class MapAgreesWithExact : public ::testing::TestWithParam<GpKernel> {};

TEST_P(MapAgreesWithExact, MeanAndSdOverTheFloor) {
  const GpInput in = synthetic(400, 7);
  const GpHyper h = hyper(GetParam());
  const ExactGp exact(in.obs, h);
  const GpFieldMap map(in, h);
  double worst_mean = 0, worst_sd = 0;
  for (double x = 0.1; x < 6; x += 0.37)
    for (double y = 0.1; y < 4; y += 0.41) {
      const GpPrediction a = exact.predict(x, y), b = map.predict(x, y);
      worst_mean = std::max(worst_mean, std::abs(a.mean_ut - b.mean_ut));
      worst_sd = std::max(worst_sd, std::abs(a.sd_ut - b.sd_ut));
    }
  // Measured worst 0.21 (SE) and 0.39 uT (Matern) of a 2.5 uT signal sd in the mean, 0.07 and
  // 0.21 uT in the sd, at tile edges: the tiles see readings 2.5 length-scales beyond them and the
  // spectrum is cut. (The Matern's sd was 0.30 off when its left-out variance was added back as a
  // floor.) A wrong basis, spectrum, residual or tiling is off by whole uT.
  EXPECT_LT(worst_mean, GetParam() == GpKernel::SquaredExponential ? 0.3 : 0.5);
  EXPECT_LT(worst_sd, GetParam() == GpKernel::SquaredExponential ? 0.12 : 0.3);
}

INSTANTIATE_TEST_SUITE_P(Kernels, MapAgreesWithExact,
                         ::testing::Values(GpKernel::SquaredExponential, GpKernel::Matern32));

// A strong Matern field (signal sd 10 uT, noise 0.3): the 3.5 % of the prior variance beyond the
// cutoff is 1.9 uT of sd, which added back would sit under the sd everywhere. Modelled as the
// residual GP, the map's sd and mean follow the exact GP's near data.
TEST(GpMap, TheMaternHasNoVarianceFloorNearData) {
  const GpInput in = synthetic(400, 7);
  GpHyper h = hyper(GpKernel::Matern32);
  h.signal_sd_ut = 10;
  const ExactGp exact(in.obs, h);
  const GpFieldMap map(in, h);
  EXPECT_GT(map.residual_length_scale(), 0.0);
  EXPECT_EQ(GpFieldMap(in, hyper(GpKernel::SquaredExponential)).residual_length_scale(), 0.0);
  double ss_mean = 0, ss_sd = 0;
  int n = 0;
  for (double x = 0.1; x < 6; x += 0.37)
    for (double y = 0.1; y < 4; y += 0.41) {
      const GpPrediction a = exact.predict(x, y), b = map.predict(x, y);
      ss_mean += (a.mean_ut - b.mean_ut) * (a.mean_ut - b.mean_ut);
      ss_sd += (a.sd_ut - b.sd_ut) * (a.sd_ut - b.sd_ut);
      ++n;
    }
  // Measured rms 0.13 uT (mean) and 0.33 uT (sd); with the floor 0.30 and 1.06 uT.
  EXPECT_LT(std::sqrt(ss_mean / n), 0.2);
  EXPECT_LT(std::sqrt(ss_sd / n), 0.5);
}

// The gradient a prediction carries is the slope of its mean: exactly for the exact GP and the
// squared-exponential map, to the residual GP's neighbour changes for the Matern map.
TEST(GpMap, TheGradientIsTheSlopeOfTheMean) {
  const GpInput in = synthetic(400, 7);
  for (GpKernel k : {GpKernel::SquaredExponential, GpKernel::Matern32}) {
    const GpHyper h = hyper(k);
    const ExactGp exact(in.obs, h);
    const GpFieldMap map(in, h);
    const double e = 1e-4;
    double worst_exact = 0, worst_map = 0, steepest = 0;
    for (double x = 0.3; x < 6; x += 0.9)
      for (double y = 0.3; y < 4; y += 0.7) {
        const GpPrediction a = exact.predict(x, y), b = map.predict(x, y);
        const double ax = (exact.predict(x + e, y).mean_ut - exact.predict(x - e, y).mean_ut) / (2 * e);
        const double ay = (exact.predict(x, y + e).mean_ut - exact.predict(x, y - e).mean_ut) / (2 * e);
        const double bx = (map.predict(x + e, y).mean_ut - map.predict(x - e, y).mean_ut) / (2 * e);
        const double by = (map.predict(x, y + e).mean_ut - map.predict(x, y - e).mean_ut) / (2 * e);
        worst_exact = std::max({worst_exact, std::abs(ax - a.grad_x), std::abs(ay - a.grad_y)});
        worst_map = std::max({worst_map, std::abs(bx - b.grad_x), std::abs(by - b.grad_y)});
        steepest = std::max(steepest, std::hypot(a.grad_x, a.grad_y));
      }
    EXPECT_LT(worst_exact, 1e-5);
    // Measured 3e-8 (SE) and 0.02 uT/m (Matern) against slopes up to about 5 uT/m.
    EXPECT_LT(worst_map, k == GpKernel::SquaredExponential ? 1e-5 : 0.1);
    EXPECT_GT(steepest, 2.0);
    // predict_many carries the same gradient.
    const std::vector<GpPrediction> many = map.predict_many({{1.1, 2.3}});
    const GpPrediction one = map.predict(1.1, 2.3);
    EXPECT_NEAR(many[0].grad_x, one.grad_x, 1e-9);
    EXPECT_NEAR(many[0].grad_y, one.grad_y, 1e-9);
  }
}

// A reading's position error costs |grad| * position_sd of spread: nothing where the field is flat.
TEST(GpMap, APositionErrorWidensTheReadingWhereTheFieldIsSteep) {
  const GpInput in = synthetic(400, 7);
  GpHyper h = hyper(GpKernel::SquaredExponential);
  h.position_sd_m = 0.2;
  const GpFieldMap map(in, h);
  const GpPrediction p = map.predict(2.1, 1.7);
  const double g2 = p.grad_x * p.grad_x + p.grad_y * p.grad_y;
  EXPECT_GT(g2, 0.5);
  EXPECT_NEAR(map.reading_sd(p), std::sqrt(p.sd_ut * p.sd_ut + 0.09 + 0.04 * g2), 1e-12);
  GpPrediction flat = p;
  flat.grad_x = flat.grad_y = 0;
  EXPECT_NEAR(map.reading_sd(flat), std::sqrt(p.sd_ut * p.sd_ut + 0.09), 1e-12);
  EXPECT_NEAR(gp_reading_var(h, p), map.reading_sd(p) * map.reading_sd(p), 1e-12);
}

TEST(GpMap, PredictManyEqualsPredict) {
  const GpInput in = synthetic(300, 3);
  const GpFieldMap map(in, hyper(GpKernel::Matern32));
  std::vector<Point2> pts;
  for (int i = 0; i < 50; ++i) pts.push_back({-2 + 0.2 * i, 0.07 * i});
  const auto many = map.predict_many(pts);
  for (size_t i = 0; i < pts.size(); ++i) {
    const GpPrediction one = map.predict(pts[i].x, pts[i].y);
    EXPECT_NEAR(many[i].mean_ut, one.mean_ut, 1e-9);
    EXPECT_NEAR(many[i].sd_ut, one.sd_ut, 1e-4);
  }
}

TEST(GpMap, FarFromDataItIsThePrior) {
  const GpInput in = synthetic(200, 5);
  const GpHyper h = hyper(GpKernel::SquaredExponential);
  const GpFieldMap map(in, h);
  const GpPrediction far = map.predict(60, -40);
  EXPECT_DOUBLE_EQ(far.mean_ut, h.mean_ut);
  EXPECT_DOUBLE_EQ(far.sd_ut, h.signal_sd_ut);
  // Near dense data the field is known far better than the prior.
  EXPECT_LT(map.predict(3, 2).sd_ut, 0.3 * h.signal_sd_ut);
  // A reading adds the noise to the field's spread.
  const GpPrediction p = map.predict(3, 2);
  EXPECT_NEAR(map.reading_sd(p), std::sqrt(p.sd_ut * p.sd_ut + 0.09), 1e-12);
}

TEST(GpMap, FitRecoversTheFieldAndIsCalibrated) {
  const GpInput in = synthetic(600, 11);
  const GpFit fit = fit_gp(in);
  EXPECT_GT(fit.cv_points, 100);
  // The calibrated factor puts just 95 % of the held-out readings inside (bisected, not at a bound).
  EXPECT_GE(fit.cv_coverage_after, 0.95);
  EXPECT_LT(fit.cv_coverage_after, 0.97);
  EXPECT_GE(fit.calibration_scale, 0.5);
  EXPECT_LE(fit.calibration_scale, 2.0);
  EXPECT_GT(fit.hyper.length_scale_m, 0.3);
  EXPECT_LT(fit.hyper.length_scale_m, 3.0);
  const GpFieldMap map(in, fit.hyper);
  const GpInput fresh = synthetic(300, 12);
  double sse = 0;
  int inside = 0;
  for (const auto& o : fresh.obs) {
    const GpPrediction p = map.predict(o.x, o.y);
    sse += (p.mean_ut - o.value) * (p.mean_ut - o.value);
    if (std::abs(p.mean_ut - o.value) <= 1.96 * map.reading_sd(p)) ++inside;
  }
  // The noise is 0.3 uT; the field's sd is about 2 uT.
  EXPECT_LT(std::sqrt(sse / 300), 0.6);
  EXPECT_GT(inside, 0.88 * 300);
  EXPECT_LT(inside, 300);
}

// Readings whose recorded positions are off by 0.15 m on a steep field (up to ~10 uT/m), and the
// same without: the calibration finds a position sd where there is one, none where there is not
// (there the noise rung above the true 0.3 uT is too wide and the factor shrinks it), and fresh
// readings fall in the 95 % interval about 95 % of the time either way.
GpInput steep(int n, unsigned seed, double position_sd) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> ux(0, 6), uy(0, 4);
  std::normal_distribution<double> e(0, 0.3), p(0, position_sd > 0 ? position_sd : 1.0);
  GpInput in;
  for (int i = 0; i < n; ++i) {
    const double x = ux(rng), y = uy(rng);
    const double f = 48 + 8 * std::sin(1.3 * x) * std::cos(0.9 * y) + 2 * std::sin(0.4 * x + 2.1 * y);
    const double px = position_sd > 0 ? x + p(rng) : x, py = position_sd > 0 ? y + p(rng) : y;
    in.obs.push_back({px, py, f + e(rng), 0.0, 0, static_cast<double>(i)});
  }
  return in;
}

double fresh_coverage(const GpInput& db, const GpHyper& h, const GpInput& fresh) {
  const GpFieldMap map(db, h);
  int inside = 0;
  for (const auto& o : fresh.obs) {
    const GpPrediction p = map.predict(o.x, o.y);
    if (std::abs(p.mean_ut - o.value) <= 1.959964 * map.reading_sd(p)) ++inside;
  }
  return static_cast<double>(inside) / static_cast<double>(fresh.obs.size());
}

TEST(GpFit, CalibrationFindsPositionErrorAndShrinksAsWellAsGrows) {
  const GpInput jittered = steep(600, 11, 0.15), exact_pos = steep(600, 11, 0.0);
  const GpFit a = fit_gp(jittered), b = fit_gp(exact_pos);
  // Measured 0.09 m (the rest of the jitter's effect is in the noise rung) and 0.
  EXPECT_GT(a.hyper.position_sd_m, 0.04);
  EXPECT_LT(b.hyper.position_sd_m, 0.02);
  // Measured 0.68: the held-out readings were 99.5 % inside before.
  EXPECT_LT(b.calibration_scale, 0.95);
  EXPECT_GT(b.cv_coverage_before, 0.97);
  const double ca = fresh_coverage(jittered, a.hyper, steep(400, 12, 0.15));
  const double cb = fresh_coverage(exact_pos, b.hyper, steep(400, 12, 0.0));
  std::printf("position sd %.3f m, scale %.2f: fresh %.1f %%; exact positions: scale %.2f, fresh %.1f %%\n",
              a.hyper.position_sd_m, a.calibration_scale, 100 * ca, b.calibration_scale, 100 * cb);
  EXPECT_GT(ca, 0.9);
  EXPECT_LT(ca, 0.99);
  EXPECT_GT(cb, 0.9);
  EXPECT_LT(cb, 0.99);
}

TEST(GpMap, BadInputIsRefusedWithAReason) {
  GpInput two;
  two.obs = {{0, 0, 48}, {1, 0, 49}};
  EXPECT_THROW(GpFieldMap(two, hyper(GpKernel::SquaredExponential)), GpError);
  EXPECT_THROW(fit_gp(two), GpError);
  GpInput one_point;
  one_point.obs = {{2, 2, 48}, {2, 2, 49}, {2, 2, 47}, {2, 2, 48.5}};
  try {
    fit_gp(one_point);
    FAIL() << "one point accepted";
  } catch (const GpError& e) {
    EXPECT_NE(std::string(e.what()).find("one point"), std::string::npos) << e.what();
  }
  GpInput nan = synthetic(20, 1);
  nan.obs[4].x = std::nan("");
  try {
    fit_gp(nan);
    FAIL() << "NaN position accepted";
  } catch (const GpError& e) {
    EXPECT_NE(std::string(e.what()).find("non-finite"), std::string::npos) << e.what();
  }
}

TEST(GpMap, TheSmallestInputGivesAFiniteMap) {
  GpInput three;
  three.obs = {{0, 0, 48}, {1, 0, 50}, {0, 1, 47}};
  const GpFit fit = fit_gp(three);
  const GpFieldMap map(three, fit.hyper);
  for (double x = -1; x <= 2; x += 0.5) {
    const GpPrediction p = map.predict(x, 0.3);
    EXPECT_TRUE(std::isfinite(p.mean_ut));
    EXPECT_TRUE(std::isfinite(p.sd_ut));
  }
}

}  // namespace
}  // namespace lodestone

namespace lodestone {
namespace {

// The raster of a map: sd small at the fingerprints, larger between them, NaN outside the room.
TEST(GpRaster, SdGrowsAwayFromFingerprintsAndOutsideRoomsIsMasked) {
  std::vector<Fingerprint> fps;
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 4; ++j) {
      Fingerprint fp;
      fp.position = {0.5 + 2.0 * i, 0.5 + 2.0 * j};
      fp.mean.fill(std::nan(""));
      fp.mean[static_cast<int>(Component::F)] = 48 + 3 * std::sin(fp.position.x) + std::cos(fp.position.y);
      fps.push_back(fp);
    }
  Site site;
  site.rooms.push_back({"Room", {{0, 0}, {9, 0}, {9, 7}, {0, 7}}});
  const GpInput in = gp_input_from_fingerprints(fps, Component::F);
  GpHyper h;
  h.mean_ut = 48;
  h.signal_sd_ut = 2;
  h.length_scale_m = 1.5;
  h.noise_sd_ut = 0.2;
  const GpFieldMap map(in, h);
  RasterParams rp;
  rp.metres_per_pixel = 0.25;
  const Raster mean = gp_raster(map, fps, site, GpRasterValue::Mean, rp);
  const Raster sd = gp_raster(map, fps, site, GpRasterValue::Sd, rp);
  ASSERT_EQ(mean.width, sd.width);
  auto at = [&](const Raster& r, double x, double y) {
    const int col = static_cast<int>((x - r.origin_x) / r.metres_per_pixel);
    const int row = r.height - 1 - static_cast<int>((y - r.origin_y) / r.metres_per_pixel);
    return r.at(col, row);
  };
  EXPECT_LT(at(sd, 0.6, 0.6), at(sd, 1.6, 1.6));   // at a fingerprint vs between four
  EXPECT_NEAR(at(mean, 2.5, 2.5), 48 + 3 * std::sin(2.5) + std::cos(2.5), 0.5);
  EXPECT_TRUE(std::isnan(at(mean, 9.2, 3.0)));      // outside the room
  EXPECT_GT(sd.max_value(), sd.min_value());
}

}  // namespace
}  // namespace lodestone
