// The tiled reduced-rank GP map agrees with the exact GP it approximates, says the prior far from
// data, and refuses input no map can be made from.
#include <cmath>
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
  // Measured worst 0.21 (SE) and 0.42 uT (Matern) of a 2.5 uT signal sd, at tile edges: the tiles
  // see readings 2.5 length-scales beyond them and the spectrum is cut; a wrong basis, spectrum or
  // tiling is off by whole uT.
  EXPECT_LT(worst_mean, GetParam() == GpKernel::SquaredExponential ? 0.3 : 0.55);
  EXPECT_LT(worst_sd, GetParam() == GpKernel::SquaredExponential ? 0.12 : 0.5);
}

INSTANTIATE_TEST_SUITE_P(Kernels, MapAgreesWithExact,
                         ::testing::Values(GpKernel::SquaredExponential, GpKernel::Matern32));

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
