// Site database exports: CSV equals the fingerprint CSV, JSON and GeoJSON parse back with the
// expected structure, GeoJSON needs a geo-reference, and the WGS84 projection puts points where
// geometry says.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>

#include "io/db_export.h"
#include "io/fingerprint_csv.h"
#include "io/json_reader.h"
#include "io_test_util.h"

namespace lodestone {
namespace {

SiteData make_site(bool geo) {
  SiteData d;
  d.site.name = "Lab \"B\"";
  d.site.rooms = {Room{"R1", {{0, 0}, {5, 0}, {5, 4}, {0, 4}}}};
  d.site.obstacles = {{{1, 1}, {2, 1}, {2, 2}}};
  if (geo) d.site.geo = GeoReference{60.0, 25.0, 0.0};
  Fingerprint a;
  a.id = 11;
  a.position = {1.5, 2.5};
  a.room = "R1";
  a.mean = {10, 20, -30, 38.4, 22.4, 31.0, 20.0};
  a.stddev = {0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7};
  a.sample_count = 50;
  Fingerprint b = a;
  b.id = 12;
  b.position = {100.0, 0.0};
  b.room = "";
  b.mean[5] = b.mean[6] = std::numeric_limits<double>::quiet_NaN();
  d.fingerprints = {a, b};
  return d;
}

TEST(DbExport, FormatNames) {
  EXPECT_EQ(export_format_from_name("GeoJSON"), ExportFormat::GeoJson);
  EXPECT_EQ(export_format_from_name("csv"), ExportFormat::Csv);
  EXPECT_FALSE(export_format_from_name("xml").has_value());
  EXPECT_EQ(export_format_for_path("a/b.json"), ExportFormat::Json);
  EXPECT_EQ(export_format_for_path("x.geojson"), ExportFormat::GeoJson);
  EXPECT_EQ(export_format_for_path("x.gpkg"), ExportFormat::GeoPackage);
  EXPECT_EQ(export_format_from_name("GeoPackage"), ExportFormat::GeoPackage);
  EXPECT_FALSE(export_format_for_path("noext").has_value());
}

TEST(DbExport, CsvIsTheFingerprintCsv) {
  const SiteData d = make_site(false);
  std::ostringstream a, b;
  export_site(a, d, ExportFormat::Csv);
  write_fingerprint_csv(b, d.site.name, d.fingerprints);
  EXPECT_EQ(a.str(), b.str());
  const auto back = parse_fingerprint_csv(a.str(), "x.csv");
  ASSERT_EQ(back.size(), 1u);
  EXPECT_EQ(back[0].site, "Lab \"B\"");
  EXPECT_EQ(back[0].fingerprints.size(), 2u);
}

TEST(DbExport, JsonHasSiteRoomsAndFingerprints) {
  std::ostringstream out;
  export_json(out, make_site(false));
  const JsonValue v = parse_json(out.str(), "export.json");
  EXPECT_EQ(*v.find("format")->string(), "lodestone-site");
  const JsonValue* site = v.find("site");
  ASSERT_NE(site, nullptr);
  EXPECT_EQ(*site->find("name")->string(), "Lab \"B\"");
  EXPECT_TRUE(site->find("geo")->is_null());
  const auto& rooms = *site->find("rooms")->array();
  ASSERT_EQ(rooms.size(), 1u);
  EXPECT_EQ(*rooms[0].find("name")->string(), "R1");
  EXPECT_EQ(rooms[0].find("outline")->array()->size(), 4u);
  EXPECT_EQ(site->find("obstacles")->array()->size(), 1u);
  const auto& fps = *v.find("fingerprints")->array();
  ASSERT_EQ(fps.size(), 2u);
  EXPECT_EQ(*fps[0].find("id")->number(), 11);
  EXPECT_EQ(*fps[0].find("n")->number(), 50);
  EXPECT_EQ(*fps[0].find("mean")->find("F_uT")->number(), 38.4);
  EXPECT_EQ(*fps[0].find("sd")->find("H_uT")->number(), 0.7);
  EXPECT_TRUE(fps[1].find("mean")->find("V_uT")->is_null());  // NaN -> null
  EXPECT_EQ(fps[0].find("mean")->object()->size(), 7u);
}

TEST(DbExport, GeoJsonRefusesASiteWithoutGeoReference) {
  // RFC 7946 coordinates are lon/lat: site metres there would put the building in the wrong place.
  std::ostringstream out;
  try {
    export_geojson(out, make_site(false));
    FAIL() << "exported GeoJSON without a geo-reference";
  } catch (const GeoReferenceRequired& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("Lab \"B\""), std::string::npos) << msg;
    EXPECT_NE(msg.find("--georef LAT,LON,BEARING_DEG"), std::string::npos) << msg;
    EXPECT_NE(msg.find("gpkg"), std::string::npos) << msg;
  }
  test::TempDir dir;
  EXPECT_THROW(export_site(dir / "x.geojson", make_site(false), ExportFormat::GeoJson), GeoReferenceRequired);
  EXPECT_FALSE(std::filesystem::exists(dir / "x.geojson"));
}

TEST(DbExport, GeoJsonInWgs84WhenGeoReferenced) {
  std::ostringstream out;
  export_geojson(out, make_site(true));
  const JsonValue v = parse_json(out.str(), "export.geojson");
  EXPECT_EQ(*v.find("type")->string(), "FeatureCollection");
  EXPECT_EQ(*v.find("lodestone")->find("coordinates")->string(), "wgs84");
  const auto& features = *v.find("features")->array();
  ASSERT_EQ(features.size(), 2u);
  EXPECT_EQ(*features[0].find("geometry")->find("type")->string(), "Point");
  const JsonValue* props = features[0].find("properties");
  EXPECT_EQ(*props->find("room")->string(), "R1");
  EXPECT_EQ(*props->find("n")->number(), 50);
  for (const char* k : {"X_uT", "Y_uT", "Z_uT", "F_uT", "Hp_uT", "V_uT", "H_uT"}) EXPECT_NE(props->find(k), nullptr) << k;
  EXPECT_TRUE(features[1].find("properties")->find("H_uT")->is_null());
  const auto& c = *features[1].find("geometry")->find("coordinates")->array();
  // 100 m east at 60 N: 100 / (6394209 * cos 60deg) rad = 0.0017921 deg of longitude.
  EXPECT_NEAR(*c[0].number(), 25.0 + 0.0017921, 2e-6);
  EXPECT_NEAR(*c[1].number(), 60.0, 1e-9);
}

TEST(DbExport, Wgs84ProjectionRotates) {
  const GeoReference north{45.0, 7.0, 0.0};
  const LonLat up = site_to_wgs84(north, {0, 1000});
  EXPECT_NEAR(up.lon_deg, 7.0, 1e-12);
  EXPECT_NEAR(up.lat_deg, 45.0 + 1000.0 / 111132.95 , 1e-5);  // ~111.13 km per degree at 45 N
  // Site +y rotated 90 deg clockwise from north points east.
  const LonLat east = site_to_wgs84(GeoReference{45.0, 7.0, 90.0}, {0, 1000});
  EXPECT_NEAR(east.lat_deg, 45.0, 1e-9);
  EXPECT_GT(east.lon_deg, 7.0 + 0.012);
  const LonLat origin = site_to_wgs84(GeoReference{45.0, 7.0, 33.0}, {0, 0});
  EXPECT_EQ(origin.lat_deg, 45.0);
  EXPECT_EQ(origin.lon_deg, 7.0);
  // Distances are preserved by the rotation.
  const LonLat r = site_to_wgs84(GeoReference{45.0, 7.0, 30.0}, {300, 400});
  const LonLat r0 = site_to_wgs84(GeoReference{45.0, 7.0, 0.0}, {500, 0});
  const double d_rot = std::hypot((r.lon_deg - 7) * std::cos(std::numbers::pi / 4) * 111.4, (r.lat_deg - 45) * 111.13);
  const double d_ref = std::hypot((r0.lon_deg - 7) * std::cos(std::numbers::pi / 4) * 111.4, (r0.lat_deg - 45) * 111.13);
  EXPECT_NEAR(d_rot, d_ref, 1e-3);
}

TEST(DbExport, WritesToPathAtomically) {
  test::TempDir dir;
  const auto file = dir / "db.geojson";
  export_site(file, make_site(true), ExportFormat::GeoJson);
  const JsonValue v = parse_json(test::read_file(file), "db.geojson");
  EXPECT_EQ(v.find("features")->array()->size(), 2u);
  test::expect_io_error([&] { export_site(dir / "missing-folder" / "x.json", make_site(false), ExportFormat::Json); },
                        IoError::Kind::Write, "x.json");
}

}  // namespace
}  // namespace lodestone
