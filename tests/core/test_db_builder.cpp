// Spatial binning of walks into fingerprints.
#include <gtest/gtest.h>

#include "fingerprint/db_builder.h"

using namespace lodestone;

TEST(DbBuilder, BinsSamplesIntoCellsAtTheirCentroid) {
  Walk w;
  w.waypoints = {{0.0, {0.1, 0.5}}, {3.0, {2.9, 0.5}}};
  for (int i = 0; i <= 30; ++i) {
    RawSample s;
    s.t = i * 0.1;
    s.mag = Vec3(0, 0, i < 10 ? 40.0 : 50.0);
    w.samples.push_back(s);
  }
  Site site;
  site.rooms = {{"A", {{0, 0}, {1.5, 0}, {1.5, 1}, {0, 1}}}, {"B", {{1.5, 0}, {3, 0}, {3, 1}, {1.5, 1}}}};
  BinningParams p;
  p.cell_m = 1.0;
  const auto fps = bin_walks({&w}, site, p);
  ASSERT_EQ(fps.size(), 3u);
  EXPECT_EQ(fps[0].room, "A");
  EXPECT_EQ(fps[2].room, "B");
  EXPECT_NEAR(fps[0].position.y, 0.5, 1e-12);
  EXPECT_GT(fps[0].position.x, 0.1);
  EXPECT_LT(fps[0].position.x, 1.0);
  EXPECT_NEAR(value(fps[0].mean, Component::F), 40.0, 1e-9);
  EXPECT_NEAR(value(fps[2].mean, Component::F), 50.0, 1e-9);
  int total = 0;
  for (const auto& f : fps) total += f.sample_count;
  EXPECT_EQ(total, 31);
  p.min_samples = 11;
  EXPECT_LT(bin_walks({&w}, site, p).size(), 3u);
  p.cell_m = 0;
  EXPECT_THROW(bin_walks({&w}, site, p), std::invalid_argument);
}
