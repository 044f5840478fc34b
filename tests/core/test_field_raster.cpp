// Heatmap rasters: cells carry their fingerprint's value, IDW is masked and never extrapolates.
#include <gtest/gtest.h>

#include <cmath>

#include "field/colormap.h"
#include "field/field_raster.h"

using namespace lodestone;

namespace {
Fingerprint fp_at(double x, double y, double f) {
  Fingerprint fp;
  fp.position = {x, y};
  fp.mean = compute_components(Vec3(0, 0, f));
  return fp;
}
}  // namespace

TEST(FieldRaster, CellMapFillsEachCell) {
  Site site;
  site.grid_cell_m = 1.0;
  const std::vector<Fingerprint> fps = {fp_at(0.5, 0.5, 40), fp_at(1.5, 0.5, 60)};
  RasterParams p;
  p.metres_per_pixel = 0.1;
  p.margin_m = 0.0;
  const Raster r = cell_raster(fps, site, Component::F, p);
  EXPECT_EQ(r.width, 20);
  EXPECT_EQ(r.height, 10);
  EXPECT_FLOAT_EQ(r.at(2, 5), 40.f);
  EXPECT_FLOAT_EQ(r.at(17, 5), 60.f);
  EXPECT_DOUBLE_EQ(r.min_value(), 40.0);
  EXPECT_DOUBLE_EQ(r.max_value(), 60.0);
}

TEST(FieldRaster, IdwInterpolatesBetweenAndMasksFarAway) {
  Site site;
  const std::vector<Fingerprint> fps = {fp_at(0, 0, 40), fp_at(2, 0, 60), fp_at(10, 0, 50)};
  RasterParams p;
  p.metres_per_pixel = 0.5;
  p.idw_radius_m = 1.5;
  const Raster r = idw_raster(fps, site, Component::F, p);
  for (int row = 0; row < r.height; ++row)
    for (int col = 0; col < r.width; ++col) {
      const float v = r.at(col, row);
      const Point2 c = r.centre(col, row);
      if (std::isfinite(v)) {
        EXPECT_GE(v, 40.f);
        EXPECT_LE(v, 60.f);
      }
      if (std::abs(c.x - 6.0) < 1.0) {
        EXPECT_TRUE(std::isnan(v)) << "extrapolated into the gap";
      }
    }
}

TEST(ColorMap, ViridisEndsAndTransparentNoData) {
  const Rgba lo = viridis(0), hi = viridis(1);
  EXPECT_EQ(lo.r, 68);
  EXPECT_EQ(hi.g, 231);
  EXPECT_EQ(viridis(1, true).r, lo.r);
  Raster r;
  r.width = 2;
  r.height = 1;
  r.values = {50.f, std::nanf("")};
  const auto px = colorize(r, 40, 60);
  EXPECT_EQ(px[3], 255);
  EXPECT_EQ(px[7], 0);
}
