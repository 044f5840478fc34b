// The GP map cache of the project file: a fit stored for a site and component is read back only
// for inputs with the same hash, survives closing the file, goes with its site, is replaced per
// component, and a damaged row or a file without the table is a cache miss rather than an error.
#include <gtest/gtest.h>

#include "io/project_file.h"
#include "io_test_util.h"
#include "raw_sqlite.h"

namespace lodestone {
namespace {

using test::raw_sql;
using test::raw_text;
using test::TempDir;

GpHyper fitted() {
  GpHyper h;
  h.kernel = GpKernel::Matern32;
  h.mean_ut = 48.25;
  h.signal_sd_ut = 4.5;
  h.length_scale_m = 1.75;
  h.noise_sd_ut = 0.4;
  h.calibration_sd_ut = 0.3;
  h.reading_sd_ut = 0.5;
  h.position_sd_m = 0.12;
  return h;
}

Site site_named(const std::string& name) {
  Site s;
  s.name = name;
  return s;
}

TEST(ProjectGpCache, StoredFitIsReadBackForTheSameInputsOnly) {
  TempDir dir;
  const auto path = dir / "p.lodestone";
  const std::uint64_t hash = 0xfedcba9876543210ULL;  // beyond int64: stored as text
  {
    ProjectFile f = ProjectFile::create(path);
    f.add_site(site_named("Hall"));
    EXPECT_FALSE(f.cached_gp_hyper("Hall", Component::F, hash)) << "a new file has no cache";
    f.store_gp_hyper("Hall", Component::F, hash, fitted());
  }
  ProjectFile f = ProjectFile::open(path);
  const auto h = f.cached_gp_hyper("Hall", Component::F, hash);
  ASSERT_TRUE(h);
  EXPECT_EQ(h->kernel, GpKernel::Matern32);
  EXPECT_DOUBLE_EQ(h->mean_ut, 48.25);
  EXPECT_DOUBLE_EQ(h->signal_sd_ut, 4.5);
  EXPECT_DOUBLE_EQ(h->length_scale_m, 1.75);
  EXPECT_DOUBLE_EQ(h->noise_sd_ut, 0.4);
  EXPECT_DOUBLE_EQ(h->calibration_sd_ut, 0.3);
  EXPECT_DOUBLE_EQ(h->reading_sd_ut, 0.5);
  EXPECT_DOUBLE_EQ(h->position_sd_m, 0.12);
  EXPECT_FALSE(f.cached_gp_hyper("Hall", Component::F, hash + 1)) << "other inputs: stale";
  EXPECT_FALSE(f.cached_gp_hyper("Hall", Component::H, hash)) << "per component";
  EXPECT_FALSE(f.cached_gp_hyper("Street", Component::F, hash)) << "no such site";
  EXPECT_EQ(raw_text(path, "SELECT input_hash FROM gp_maps"), "fedcba9876543210");
}

TEST(ProjectGpCache, ANewFitReplacesTheOldAndTheSiteTakesItsCacheAlong) {
  TempDir dir;
  const auto path = dir / "p.lodestone";
  ProjectFile f = ProjectFile::create(path);
  f.add_site(site_named("Hall"));
  f.store_gp_hyper("Hall", Component::F, 1, fitted());
  GpHyper other = fitted();
  other.length_scale_m = 3.0;
  f.store_gp_hyper("Hall", Component::F, 2, other);
  EXPECT_FALSE(f.cached_gp_hyper("Hall", Component::F, 1));
  ASSERT_TRUE(f.cached_gp_hyper("Hall", Component::F, 2));
  EXPECT_DOUBLE_EQ(f.cached_gp_hyper("Hall", Component::F, 2)->length_scale_m, 3.0);
  f.store_gp_hyper("Hall", Component::V, 2, fitted());
  f.delete_site("Hall");
  EXPECT_EQ(raw_text(path, "SELECT COUNT(*) FROM gp_maps"), "0");
  EXPECT_THROW(f.store_gp_hyper("Hall", Component::F, 1, fitted()), IoError);
}

TEST(ProjectGpCache, ADamagedRowIsACacheMiss) {
  TempDir dir;
  const auto path = dir / "p.lodestone";
  {
    ProjectFile f = ProjectFile::create(path);
    f.add_site(site_named("Hall"));
    f.store_gp_hyper("Hall", Component::F, 7, fitted());
  }
  raw_sql(path, "UPDATE gp_maps SET length_scale_m = -1");
  EXPECT_FALSE(ProjectFile::open(path).cached_gp_hyper("Hall", Component::F, 7));
  raw_sql(path, "UPDATE gp_maps SET length_scale_m = 1, kernel = 'cubic'");
  EXPECT_FALSE(ProjectFile::open(path).cached_gp_hyper("Hall", Component::F, 7));
}

}  // namespace
}  // namespace lodestone
