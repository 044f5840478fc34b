// GeoPackage export: the required tables and pragmas, one layer per kind of feature, the standard
// geometry blob decoded byte by byte, WGS84 or the local CRS by geo-reference, NULL for NaN, and no
// file left behind by a failed export. GDAL reading the same files is tests/cli/test_cli_gis.cpp.
#include <gtest/gtest.h>
#include <sqlite3.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <sstream>
#include <vector>

#include "io/db_export.h"
#include "io/gpkg_export.h"
#include "io/gpkg_writer.h"
#include "io_test_util.h"
#include "raw_sqlite.h"

namespace lodestone {
namespace {

namespace fs = std::filesystem;
using test::raw_count;
using test::raw_text;

SiteData lab(bool geo) {
  SiteData d;
  d.site.name = "Lab";
  d.site.rooms = {Room{"Office", {{0, 0}, {6, 0}, {6, 4}, {0, 4}}}, Room{"Hall", {{6, 0}, {10, 0}, {10, 4}}}};
  d.site.obstacles = {{{1, 1}, {2, 1}, {2, 2}, {1, 2}}};
  if (geo) d.site.geo = GeoReference{51.0, 4.0, 30.0};
  for (int i = 0; i < 3; ++i) {
    Fingerprint fp;
    fp.id = 40 + i;
    fp.position = {0.5 + 2.0 * i, 3.5};
    fp.room = i < 2 ? "Office" : "";
    fp.mean = {10, 20, -30, 38.4 + i, 22.4, 31.0, 20.0};
    fp.stddev = {0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7};
    fp.sample_count = 100 + i;
    fp.sensor_id = "sim:demo";
    fp.note = i == 1 ? "by the door" : "";
    d.fingerprints.push_back(fp);
  }
  d.fingerprints[2].mean[5] = std::numeric_limits<double>::quiet_NaN();
  return d;
}

std::vector<std::uint8_t> raw_blob(const fs::path& file, const std::string& sql) {
  sqlite3* db = nullptr;
  sqlite3_stmt* st = nullptr;
  std::vector<std::uint8_t> out;
  EXPECT_EQ(sqlite3_open(file.c_str(), &db), SQLITE_OK);
  EXPECT_EQ(sqlite3_prepare_v2(db, sql.c_str(), -1, &st, nullptr), SQLITE_OK) << sql;
  if (sqlite3_step(st) == SQLITE_ROW) {
    const auto* p = static_cast<const std::uint8_t*>(sqlite3_column_blob(st, 0));
    out.assign(p, p + sqlite3_column_bytes(st, 0));
  }
  sqlite3_finalize(st);
  sqlite3_close(db);
  return out;
}

std::uint32_t u32_at(const std::vector<std::uint8_t>& b, std::size_t at) {
  std::uint32_t v = 0;
  std::memcpy(&v, b.data() + at, 4);
  return v;
}

double f64_at(const std::vector<std::uint8_t>& b, std::size_t at) {
  double v = 0;
  std::memcpy(&v, b.data() + at, 8);
  return v;
}

TEST(GpkgExport, HasTheRequiredTablesAndLayers) {
  test::TempDir dir;
  const fs::path file = dir / "lab.gpkg";
  export_site(file, lab(false), ExportFormat::GeoPackage);
  EXPECT_EQ(raw_count(file, "PRAGMA application_id"), 0x47504B47);  // "GPKG"
  EXPECT_EQ(raw_count(file, "PRAGMA user_version"), 10300);
  EXPECT_EQ(raw_text(file, "PRAGMA integrity_check"), "ok");
  EXPECT_EQ(raw_count(file, "SELECT count(*) FROM gpkg_spatial_ref_sys WHERE srs_id IN (-1, 0)"), 2);
  EXPECT_EQ(raw_count(file, "SELECT count(*) FROM gpkg_contents WHERE data_type = 'features'"), 3);
  EXPECT_EQ(raw_text(file, "SELECT geometry_type_name FROM gpkg_geometry_columns WHERE table_name = 'fingerprints'"), "POINT");
  EXPECT_EQ(raw_text(file, "SELECT geometry_type_name FROM gpkg_geometry_columns WHERE table_name = 'rooms'"), "POLYGON");
  EXPECT_EQ(raw_count(file, "SELECT count(*) FROM fingerprints"), 3);
  EXPECT_EQ(raw_count(file, "SELECT count(*) FROM rooms"), 2);
  EXPECT_EQ(raw_count(file, "SELECT count(*) FROM obstacles"), 1);
  EXPECT_EQ(raw_text(file, "SELECT note FROM fingerprints WHERE id = 41"), "by the door");
  EXPECT_EQ(raw_count(file, "SELECT n FROM fingerprints WHERE id = 42"), 102);
  EXPECT_EQ(raw_text(file, "SELECT V_uT FROM fingerprints WHERE id = 42"), "<null>");  // NaN
  EXPECT_EQ(raw_text(file, "SELECT sd_H_uT FROM fingerprints WHERE id = 40"), "0.7");
  EXPECT_EQ(raw_text(file, "SELECT area_m2 FROM rooms WHERE name = 'Hall'"), "8.0");
  // Without a geo-reference: the local CRS in metres, and the extent is the site's.
  const std::string srs = raw_text(file, "SELECT srs_id FROM gpkg_contents WHERE table_name = 'fingerprints'");
  EXPECT_EQ(srs, "100000");
  EXPECT_NE(raw_text(file, "SELECT definition FROM gpkg_spatial_ref_sys WHERE srs_id = 100000").find("LOCAL_CS"),
            std::string::npos);
  EXPECT_EQ(raw_text(file, "SELECT max_x FROM gpkg_contents WHERE table_name = 'fingerprints'"), "4.5");
  EXPECT_EQ(raw_text(file, "SELECT max_x FROM gpkg_contents WHERE table_name = 'rooms'"), "10.0");
}

TEST(GpkgExport, GeometryBlobsAreStandard) {
  test::TempDir dir;
  const fs::path file = dir / "lab.gpkg";
  export_gpkg(file, lab(false));
  const auto point = raw_blob(file, "SELECT geom FROM fingerprints WHERE id = 41");
  ASSERT_EQ(point.size(), 8u + 21u);
  EXPECT_EQ(point[0], 'G');
  EXPECT_EQ(point[1], 'P');
  EXPECT_EQ(point[2], 0);     // version 1
  EXPECT_EQ(point[3], 0x01);  // little-endian, no envelope
  EXPECT_EQ(u32_at(point, 4), 100000u);
  EXPECT_EQ(point[8], 1);  // WKB little-endian
  EXPECT_EQ(u32_at(point, 9), 1u);  // Point
  EXPECT_EQ(f64_at(point, 13), 2.5);
  EXPECT_EQ(f64_at(point, 21), 3.5);

  const auto tri = raw_blob(file, "SELECT geom FROM rooms WHERE name = 'Hall'");
  ASSERT_EQ(tri.size(), 8u + 32u + 13u + 4u * 16u);  // the ring closed: 4 vertices
  EXPECT_EQ(tri[3], 0x03);  // little-endian, xy envelope
  EXPECT_EQ(f64_at(tri, 8), 6.0);    // min x
  EXPECT_EQ(f64_at(tri, 16), 10.0);  // max x
  EXPECT_EQ(f64_at(tri, 24), 0.0);   // min y
  EXPECT_EQ(f64_at(tri, 32), 4.0);   // max y
  EXPECT_EQ(u32_at(tri, 41), 3u);    // Polygon
  EXPECT_EQ(u32_at(tri, 45), 1u);    // rings
  EXPECT_EQ(u32_at(tri, 49), 4u);    // points
  EXPECT_EQ(f64_at(tri, 53), f64_at(tri, 53 + 3 * 16));  // closed
}

TEST(GpkgExport, GeoReferencedSitesAreInWgs84) {
  test::TempDir dir;
  const fs::path file = dir / "lab.gpkg";
  const SiteData d = lab(true);
  export_gpkg(file, d);
  EXPECT_EQ(raw_text(file, "SELECT srs_id FROM gpkg_geometry_columns WHERE table_name = 'fingerprints'"), "4326");
  EXPECT_EQ(raw_text(file, "SELECT organization FROM gpkg_spatial_ref_sys WHERE srs_id = 4326"), "EPSG");
  const auto point = raw_blob(file, "SELECT geom FROM fingerprints WHERE id = 42");
  ASSERT_EQ(point.size(), 29u);
  EXPECT_EQ(u32_at(point, 4), 4326u);
  const LonLat want = site_to_wgs84(*d.site.geo, d.fingerprints[2].position);
  EXPECT_EQ(f64_at(point, 13), want.lon_deg);
  EXPECT_EQ(f64_at(point, 21), want.lat_deg);
  // The site metres stay as attributes.
  EXPECT_EQ(raw_text(file, "SELECT x_m FROM fingerprints WHERE id = 42"), "4.5");
}

TEST(GpkgExport, GridLayerHasMeanAndSdPerComponent) {
  test::TempDir dir;
  const fs::path file = dir / "grid.gpkg";
  FieldGrid g;
  g.spacing_m = 1.0;
  g.points = {{0.5, 0.5}, {1.5, 0.5}};
  g.layers = {FieldGridLayer{Component::F, {49.0, 50.0}, {0.3, 0.4}},
              FieldGridLayer{Component::H, {20.0, 21.0}, {0.5, std::numeric_limits<double>::quiet_NaN()}}};
  export_grid(file, lab(false).site, g, ExportFormat::GeoPackage);
  EXPECT_EQ(raw_count(file, "SELECT count(*) FROM field_grid"), 2);
  EXPECT_EQ(raw_text(file, "SELECT F_mean_uT FROM field_grid WHERE x_m = 1.5"), "50.0");
  EXPECT_EQ(raw_text(file, "SELECT H_sd_uT FROM field_grid WHERE x_m = 1.5"), "<null>");
  EXPECT_EQ(raw_count(file, "SELECT count(*) FROM rooms"), 2);
}

TEST(GpkgExport, AFailedExportLeavesTheOldFile) {
  test::TempDir dir;
  const fs::path file = dir / "lab.gpkg";
  export_gpkg(file, lab(false));
  SiteData bad = lab(false);
  bad.fingerprints[1].position.x = std::numeric_limits<double>::infinity();
  EXPECT_THROW(export_gpkg(file, bad), std::invalid_argument);
  EXPECT_EQ(raw_count(file, "SELECT count(*) FROM fingerprints"), 3);
  int entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir.path())) ++entries;
  EXPECT_EQ(entries, 1);  // no temp file left
  test::expect_io_error([&] { export_gpkg(dir / "no-such-folder" / "x.gpkg", lab(false)); }, IoError::Kind::Write,
                        "x.gpkg");
  std::ostringstream out;
  EXPECT_THROW(export_site(out, lab(false), ExportFormat::GeoPackage), std::invalid_argument);
}

}  // namespace
}  // namespace lodestone
