// Exports for GIS tools, read back by GDAL's ogrinfo (gdal-bin, installed by scripts/install-deps
// for the tests only): GeoPackage layers, counts and extents in WGS 84 and in site metres, GeoJSON
// refused without a geo-reference and accepted with --georef, and a project read while another
// process holds it open for writing (as the GUI does while a survey records).
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <regex>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

#include "cli_run.h"
#include "io/project_file.h"

namespace fs = std::filesystem;
using lodestone::test::CliRun;
using lodestone::test::cli_work_dir;
using lodestone::test::run_cli;
using lodestone::test::run_shell;

namespace {

bool have_ogrinfo() { return run_shell("command -v ogrinfo").exit_code == 0; }

struct OgrLayer {
  std::string geometry;
  long features = -1;
  double min_x = NAN, min_y = NAN, max_x = NAN, max_y = NAN;
};

// `ogrinfo -so -al FILE`: every layer's geometry type, feature count and extent.
std::map<std::string, OgrLayer> ogr_layers(const fs::path& file, std::string* raw = nullptr) {
  const CliRun r = run_shell("ogrinfo -ro -so -al '" + file.string() + "'");
  EXPECT_EQ(r.exit_code, 0) << r.out;
  if (raw) *raw = r.out;
  std::map<std::string, OgrLayer> layers;
  OgrLayer* cur = nullptr;
  const std::regex name_re(R"(^Layer name: (.+)$)"), geom_re(R"(^Geometry: (.+)$)"), count_re(R"(^Feature Count: (\d+))");
  const std::regex extent_re(R"(^Extent: \(([-0-9.e+]+), ([-0-9.e+]+)\) - \(([-0-9.e+]+), ([-0-9.e+]+)\))");
  std::size_t start = 0;
  while (start < r.out.size()) {
    std::size_t end = r.out.find('\n', start);
    if (end == std::string::npos) end = r.out.size();
    const std::string line = r.out.substr(start, end - start);
    start = end + 1;
    std::smatch m;
    if (std::regex_search(line, m, name_re)) {
      cur = &layers[m[1]];
    } else if (cur && std::regex_search(line, m, geom_re)) {
      cur->geometry = m[1];
    } else if (cur && std::regex_search(line, m, count_re)) {
      cur->features = std::stol(m[1]);
    } else if (cur && std::regex_search(line, m, extent_re)) {
      cur->min_x = std::stod(m[1]);
      cur->min_y = std::stod(m[2]);
      cur->max_x = std::stod(m[3]);
      cur->max_y = std::stod(m[4]);
    }
  }
  return layers;
}

const fs::path& demo() {
  static const fs::path path = [] {
    const fs::path d = cli_work_dir() / "gis-demo";
    const CliRun r = run_cli("demo --out '" + d.string() + "'");
    EXPECT_EQ(r.exit_code, 0) << r.out;
    return d / "demo.lodestone";
  }();
  return path;
}

std::string q(const fs::path& p) { return "'" + p.string() + "'"; }

TEST(CliGis, GeoPackageOfAGeoReferencedSiteOpensInGdalInWgs84) {
  if (!have_ogrinfo()) GTEST_SKIP() << "ogrinfo not installed (gdal-bin; scripts/install-deps installs it)";
  const fs::path out = cli_work_dir() / "house.gpkg";
  const CliRun r = run_cli("export " + q(demo()) + " --format gpkg -o " + q(out));
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NE(r.out.find("217 fingerprints of House"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("(WGS 84)"), std::string::npos) << r.out;
  std::string raw;
  const auto layers = ogr_layers(out, &raw);
  EXPECT_NE(raw.find("using driver `GPKG'"), std::string::npos) << raw;
  ASSERT_EQ(layers.count("fingerprints"), 1u) << raw;
  ASSERT_EQ(layers.count("rooms"), 1u) << raw;
  ASSERT_EQ(layers.count("obstacles"), 1u) << raw;
  const OgrLayer& fp = layers.at("fingerprints");
  EXPECT_EQ(fp.geometry, "Point");
  EXPECT_EQ(fp.features, 217);
  // The demo house is geo-referenced near Antwerp: a 14 x 16 m house spans ~0.0003 degrees.
  EXPECT_GT(fp.min_x, 4.41);
  EXPECT_LT(fp.max_x, 4.42);
  EXPECT_GT(fp.min_y, 51.17);
  EXPECT_LT(fp.max_y, 51.18);
  EXPECT_LT(fp.max_y - fp.min_y, 0.0003);
  EXPECT_EQ(layers.at("rooms").geometry, "Polygon");
  EXPECT_GE(layers.at("rooms").features, 3);
  EXPECT_GE(layers.at("obstacles").features, 1);
  EXPECT_NE(raw.find("WGS 84"), std::string::npos) << raw;
  // Attributes GDAL sees: every component's mean and sd.
  for (const char* field : {"F_uT: Real", "sd_F_uT: Real", "room: String", "n: Integer", "note: String"})
    EXPECT_NE(raw.find(field), std::string::npos) << field << "\n" << raw;
}

TEST(CliGis, GeoPackageOfASiteWithoutGeoReferenceIsInSiteMetres) {
  if (!have_ogrinfo()) GTEST_SKIP() << "ogrinfo not installed (gdal-bin; scripts/install-deps installs it)";
  const fs::path out = cli_work_dir() / "street.gpkg";
  const CliRun r = run_cli("export " + q(demo()) + " --site Street --format gpkg -o " + q(out));
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NE(r.out.find("site metres, local CRS"), std::string::npos) << r.out;
  std::string raw;
  const auto layers = ogr_layers(out, &raw);
  ASSERT_EQ(layers.count("fingerprints"), 1u) << raw;
  const OgrLayer& fp = layers.at("fingerprints");
  EXPECT_EQ(fp.features, 75);
  // Site metres: the 5 x 15 m street's cell centres, 0.5 .. 4.5 by 0.5 .. 14.5, not degrees.
  EXPECT_DOUBLE_EQ(fp.min_x, 0.5);
  EXPECT_DOUBLE_EQ(fp.min_y, 0.5);
  EXPECT_DOUBLE_EQ(fp.max_x, 4.5);
  EXPECT_DOUBLE_EQ(fp.max_y, 14.5);
  EXPECT_EQ(layers.at("rooms").features, 1);
  EXPECT_DOUBLE_EQ(layers.at("rooms").max_y, 15.0);
  EXPECT_NE(raw.find("Lodestone site frame: Street"), std::string::npos) << raw;
  // ogr2ogr converts it (a real reader of every feature, not only the header).
  const fs::path csv = cli_work_dir() / "street-from-gpkg.csv";
  const CliRun conv = run_shell("ogr2ogr -f CSV " + q(csv) + " " + q(out) + " fingerprints");
  ASSERT_EQ(conv.exit_code, 0) << conv.out;
  EXPECT_TRUE(fs::exists(csv));
}

TEST(CliGis, GeoJsonNeedsAGeoReferenceAndTakesOneFromTheCommandLine) {
  const fs::path out = cli_work_dir() / "street.geojson";
  fs::remove(out);
  const CliRun refused = run_cli("export " + q(demo()) + " --site Street --format geojson -o " + q(out));
  EXPECT_EQ(refused.exit_code, 1) << refused.out;
  EXPECT_NE(refused.out.find("no geo-reference"), std::string::npos) << refused.out;
  EXPECT_NE(refused.out.find("--georef LAT,LON,BEARING_DEG"), std::string::npos) << refused.out;
  EXPECT_FALSE(fs::exists(out));
  const CliRun grid = run_cli("export " + q(demo()) + " --site Street --grid gp --format geojson -o " + q(out));
  EXPECT_EQ(grid.exit_code, 1) << grid.out;
  EXPECT_FALSE(fs::exists(out));

  const CliRun bad = run_cli("export " + q(demo()) + " --site Street --format geojson --georef 95,4,0 -o " + q(out));
  EXPECT_EQ(bad.exit_code, 2) << bad.out;
  EXPECT_EQ(run_cli("export " + q(demo()) + " --format geojson --georef 51,4 -o " + q(out)).exit_code, 2);
  EXPECT_EQ(run_cli("export " + q(demo()) + " --format geojson --georef 51,4,nan -o " + q(out)).exit_code, 2);

  const CliRun ok = run_cli("export " + q(demo()) + " --site Street --format geojson --georef 51.2,4.4,30 -o " + q(out));
  ASSERT_EQ(ok.exit_code, 0) << ok.out;
  if (!have_ogrinfo()) GTEST_SKIP() << "ogrinfo not installed (gdal-bin; scripts/install-deps installs it)";
  const auto layers = ogr_layers(out);
  ASSERT_EQ(layers.size(), 1u);
  const OgrLayer& l = layers.begin()->second;
  EXPECT_EQ(l.features, 75);
  EXPECT_GT(l.min_y, 51.19);
  EXPECT_LT(l.max_y, 51.21);
  EXPECT_GT(l.min_x, 4.39);
  EXPECT_LT(l.max_x, 4.41);
}

TEST(CliGis, ReadsAProjectThatAnotherProcessHoldsForWriting) {
  // The GUI holds its project open (lock + WAL) while it records; exports and evaluations from the
  // CLI must still read it, and see every cell already committed.
  const fs::path copy = cli_work_dir() / "held.lodestone";
  fs::copy_file(demo(), copy, fs::copy_options::overwrite_existing);
  lodestone::ProjectFile held = lodestone::ProjectFile::open(copy);
  lodestone::Fingerprint extra = held.load().sites[0].fingerprints[0];
  extra.id = 0;
  extra.position = {0.25, 0.25};
  extra.note = "recorded while the CLI reads";
  const std::string site = held.load().sites[0].site.name;
  held.add_fingerprint(site, extra);
  const fs::path csv = cli_work_dir() / "held.csv";
  const CliRun r = run_cli("export " + q(copy) + " --site '" + site + "' --format csv -o " + q(csv));
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NE(r.out.find("218 fingerprints"), std::string::npos) << r.out;
  // Writing is still exclusive: an import over the held file is refused with the reason.
  const CliRun w = run_cli("import fingerprints-csv " + q(csv) + " -o " + q(copy) + " --force");
  EXPECT_NE(w.exit_code, 0) << w.out;
  EXPECT_NE(w.out.find("open in another Lodestone window"), std::string::npos) << w.out;
  // The holder's file is intact and still writable.
  extra.id = 0;
  extra.position = {0.75, 0.25};
  held.add_fingerprint(site, extra);
  EXPECT_EQ(held.load().sites[0].fingerprints.size(), 219u);
}

}  // namespace
