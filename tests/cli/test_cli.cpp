// lodestone-cli end to end: demo outputs, the JSON contract of evaluate/localize, import/export
// round trips, build-db on real data, and clear failures (exit codes, messages) on bad input.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

#include "io/json_reader.h"

namespace fs = std::filesystem;
using lodestone::JsonValue;

namespace {

struct CliRun {
  int exit_code = -1;
  std::string out;  // stdout and stderr together
};

CliRun cli(const std::string& args) {
  const std::string cmd = std::string(LODESTONE_CLI) + " " + args + " 2>&1";
  CliRun r;
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return r;
  std::array<char, 4096> buf{};
  size_t n = 0;
  while ((n = fread(buf.data(), 1, buf.size(), p)) > 0) r.out.append(buf.data(), n);
  const int status = pclose(p);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

const fs::path& work_dir() {
  static const fs::path dir = [] {
    fs::path d = fs::temp_directory_path() / ("lodestone-cli-test-" + std::to_string(::getpid()));
    fs::create_directories(d);
    return d;
  }();
  return dir;
}

// The demo project, made once for the suite.
const fs::path& demo_dir() {
  static const fs::path dir = [] {
    const fs::path d = work_dir() / "demo";
    const CliRun r = cli("demo --out " + d.string());
    EXPECT_EQ(r.exit_code, 0) << r.out;
    return d;
  }();
  return dir;
}

double number(const JsonValue& v, const char* key) {
  const JsonValue* m = v.find(key);
  EXPECT_NE(m, nullptr) << key;
  if (!m || !m->number()) return -1;
  return *m->number();
}

void expect_summary_keys(const JsonValue& v) {
  for (const char* k : {"n", "mean_m", "median_m", "p90_m", "min_m", "max_m", "within_1m_pct", "room_pct"})
    EXPECT_NE(v.find(k), nullptr) << "missing key " << k;
  EXPECT_LE(number(v, "min_m"), number(v, "median_m"));
  EXPECT_LE(number(v, "median_m"), number(v, "p90_m"));
  EXPECT_LE(number(v, "p90_m"), number(v, "max_m"));
}

}  // namespace

TEST(Cli, DemoWritesProjectHeatmapAndReport) {
  const fs::path d = demo_dir();
  for (const char* f : {"demo.lodestone", "heatmap-F.png", "report.md", "evaluation.json"})
    EXPECT_TRUE(fs::exists(d / f)) << f;
  EXPECT_GT(fs::file_size(d / "heatmap-F.png"), 10000u);
  std::ifstream png(d / "heatmap-F.png", std::ios::binary);
  char sig[8] = {};
  png.read(sig, 8);
  EXPECT_EQ(std::string(sig + 1, 3), "PNG");
}

TEST(Cli, EvaluateJsonContract) {
  const CliRun r = cli("evaluate " + (demo_dir() / "demo.lodestone").string() + " --components xyz --json");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const JsonValue v = lodestone::parse_json(r.out, "evaluate");
  expect_summary_keys(v);
  EXPECT_GT(number(v, "n"), 150);
  EXPECT_EQ(*v.find("components")->string(), "xyz");
  EXPECT_EQ(*v.find("protocol")->string(), "loo");
  EXPECT_GT(number(v, "room_pct"), 0.0);
}

TEST(Cli, EvaluateTableIxLayoutAndRoomKnown) {
  const std::string project = (demo_dir() / "demo.lodestone").string();
  const CliRun all = cli("evaluate " + project);
  ASSERT_EQ(all.exit_code, 0) << all.out;
  for (const char* s : {"Table IX", "mean [m]", "< 1 m [%]", "room [%]", "X,Y,Z", "H,Z"})
    EXPECT_NE(all.out.find(s), std::string::npos) << s;
  const CliRun global = cli("evaluate " + project + " --components f --json");
  const CliRun room = cli("evaluate " + project + " --components f --room-known --json");
  const CliRun self = cli("evaluate " + project + " --components f --protocol include-self --json");
  const double g = number(lodestone::parse_json(global.out, "g"), "mean_m");
  EXPECT_LT(number(lodestone::parse_json(room.out, "r"), "mean_m"), g);
  EXPECT_LT(number(lodestone::parse_json(self.out, "s"), "mean_m"), g);
}

TEST(Cli, LocalizeDemoWalk) {
  const std::string project = (demo_dir() / "demo.lodestone").string();
  const CliRun r = cli("localize --db " + project + " --walk " + project + " --components hz --every 1 --json");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const JsonValue v = lodestone::parse_json(r.out, "localize");
  expect_summary_keys(v);
  EXPECT_GT(number(v, "n"), 20);
  EXPECT_LT(number(v, "mean_m"), 5.0);
  const CliRun table = cli("localize --db " + project + " --walk " + project + " --every 2");
  EXPECT_NE(table.out.find("Table XI"), std::string::npos) << table.out;
}

TEST(Cli, ExportImportRoundTrip) {
  const std::string project = (demo_dir() / "demo.lodestone").string();
  const fs::path csv = work_dir() / "house.csv", geo = work_dir() / "house.geojson", back = work_dir() / "back.lodestone";
  ASSERT_EQ(cli("export " + project + " --format csv -o " + csv.string()).exit_code, 0);
  const CliRun g = cli("export " + project + " --format geojson -o " + geo.string());
  ASSERT_EQ(g.exit_code, 0) << g.out;
  std::ifstream gs(geo);
  const std::string geo_text((std::istreambuf_iterator<char>(gs)), {});
  EXPECT_NE(geo_text.find("FeatureCollection"), std::string::npos);
  const CliRun imp = cli("import fingerprints-csv " + csv.string() + " -o " + back.string() + " --force");
  ASSERT_EQ(imp.exit_code, 0) << imp.out;
  const CliRun a = cli("evaluate " + project + " --components xyz --json");
  const CliRun b = cli("evaluate " + back.string() + " --components xyz --json");
  EXPECT_DOUBLE_EQ(number(lodestone::parse_json(a.out, "a"), "mean_m"),
                   number(lodestone::parse_json(b.out, "b"), "mean_m"));
}

TEST(Cli, BuildDbFromRealWalkAndLocalize) {
  const std::string eight = std::string(LODESTONE_DATASETS) + "/kok-solin-1d-magslam/eight.csv";
  const fs::path db = work_dir() / "eight.lodestone";
  const CliRun b = cli("build-db " + eight + " --cell 0.25 -o " + db.string());
  ASSERT_EQ(b.exit_code, 0) << b.out;
  // Locating the walk against its own binned database (same device orientation at each place, so
  // X', Y', Z' are usable) must be far better than the 1.35 m of always answering the centroid.
  const CliRun r = cli("localize --db " + db.string() + " --walk " + eight + " --components xyz --sigma 1 --every 1 --json");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_LT(number(lodestone::parse_json(r.out, "l"), "mean_m"), 0.8);
}

TEST(Cli, BuildDbNeverOverwritesAProjectUnlessForced) {
  const std::string eight = std::string(LODESTONE_DATASETS) + "/kok-solin-1d-magslam/eight.csv";
  const fs::path db = work_dir() / "kept.lodestone";
  std::ofstream(db) << "an existing survey";
  const CliRun refused = cli("build-db " + eight + " --cell 0.25 -o " + db.string());
  EXPECT_EQ(refused.exit_code, 1);
  EXPECT_NE(refused.out.find("--force"), std::string::npos) << refused.out;
  std::ifstream in(db);
  EXPECT_EQ(std::string((std::istreambuf_iterator<char>(in)), {}), "an existing survey");
  const CliRun forced = cli("build-db " + eight + " --cell 0.25 --force -o " + db.string());
  EXPECT_EQ(forced.exit_code, 0) << forced.out;
  EXPECT_GT(fs::file_size(db), 1000u);
}

TEST(Cli, ImportIlcFloor) {
  const fs::path out = work_dir() / "ilc.lodestone";
  const CliRun r = cli("import ilc " + std::string(LODESTONE_DATASETS) + "/ilc20-site2-F8 -o " + out.string() + " --force");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NE(r.out.find("24 walks"), std::string::npos) << r.out;
}

TEST(Cli, ClearErrorsOnBadInput) {
  const fs::path garbage = work_dir() / "garbage.lodestone";
  std::ofstream(garbage) << "this is not a database\x01\x02\x03";
  CliRun r = cli("evaluate " + garbage.string());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.out.find("garbage.lodestone"), std::string::npos) << r.out;
  r = cli("evaluate " + (work_dir() / "missing.lodestone").string());
  EXPECT_EQ(r.exit_code, 1);
  r = cli("evaluate " + (demo_dir() / "demo.lodestone").string() + " --components abc");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.out.find("--components"), std::string::npos);
  r = cli("evaluate " + (demo_dir() / "demo.lodestone").string() + " --sigma NaN");
  EXPECT_EQ(r.exit_code, 2);
  r = cli("frobnicate");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(cli("evaluate --help").exit_code, 0);
}

TEST(Cli, HeatmapMethodComponentAndRangeOptions) {
  const std::string project = (demo_dir() / "demo.lodestone").string();
  const fs::path cells = work_dir() / "hm-cells.png", idw = work_dir() / "hm-idw.png";
  CliRun r = cli("heatmap " + project + " --component F --method cells --range 30:70 -o " + cells.string());
  ASSERT_EQ(r.exit_code, 0) << r.out;
  r = cli("heatmap " + project + " --component F --method idw --range 30:70 -o " + idw.string());
  ASSERT_EQ(r.exit_code, 0) << r.out;
  auto slurp = [](const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  };
  EXPECT_GT(fs::file_size(cells), 10000u);
  EXPECT_NE(slurp(cells), slurp(idw));  // the two methods draw different maps
  // The older spelling still works and draws the same interpolated map.
  const fs::path old = work_dir() / "hm-old.png";
  r = cli("heatmap " + project + " --interpolate --range 30:70 -o " + old.string());
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_EQ(slurp(old), slurp(idw));
  r = cli("heatmap " + project + " --method kriging -o " + (work_dir() / "x.png").string());
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.out.find("--method must be cells, idw or gp"), std::string::npos) << r.out;
  r = cli("heatmap " + project + " --range 70:30 -o " + (work_dir() / "x.png").string());
  EXPECT_EQ(r.exit_code, 2) << r.out;
}

TEST(Cli, HeatmapGaussianProcessMeanAndSd) {
  const std::string project = (demo_dir() / "demo.lodestone").string();
  const fs::path mean = work_dir() / "hm-gp.png", sd = work_dir() / "hm-gp-sd.png", cells = work_dir() / "hm-c.png";
  for (const auto& [args, out] : {std::pair{std::string("--method gp"), mean}, std::pair{std::string("--method gp --show sd"), sd},
                                  std::pair{std::string("--method cells"), cells}}) {
    const CliRun r = cli("heatmap " + project + " " + args + " -o " + out.string());
    ASSERT_EQ(r.exit_code, 0) << args << ": " << r.out;
    EXPECT_GT(fs::file_size(out), 10000u) << args;
  }
  auto slurp = [](const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  };
  EXPECT_NE(slurp(mean), slurp(sd));
  EXPECT_NE(slurp(mean), slurp(cells));
  // Only the GP map has an uncertainty to show.
  const CliRun bad = cli("heatmap " + project + " --method idw --show sd -o " + (work_dir() / "x.png").string());
  EXPECT_EQ(bad.exit_code, 2) << bad.out;
  EXPECT_NE(bad.out.find("--show sd needs --method gp"), std::string::npos) << bad.out;
}

TEST(Cli, MapTestScoresEveryMethodOnTheSameReadings) {
  const std::string eight = std::string(LODESTONE_DATASETS) + "/kok-solin-1d-magslam/eight.csv";
  const std::string common = "map-test " + eight + " --test " + eight + " --db-span 0:0.5 --test-span 0.5:1 --every 0.5 --json";
  const CliRun gp = cli(common + " --method gp");
  const CliRun cells = cli(common + " --method cells");
  ASSERT_EQ(gp.exit_code, 0) << gp.out;
  ASSERT_EQ(cells.exit_code, 0) << cells.out;
  const JsonValue g = lodestone::parse_json(gp.out, "gp"), c = lodestone::parse_json(cells.out, "cells");
  for (const char* k : {"n", "rmse_ut", "mae_ut", "coverage95_pct", "method", "component"}) {
    EXPECT_NE(g.find(k), nullptr) << k;
    EXPECT_NE(c.find(k), nullptr) << k;
  }
  EXPECT_EQ(number(g, "n"), number(c, "n"));
  EXPECT_GT(number(g, "n"), 30);
  EXPECT_TRUE(c.find("coverage95_pct")->is_null());
  EXPECT_GT(number(g, "coverage95_pct"), 80);
  // F of this walk has a 3.8 uT sd; a map that predicts nothing is off by about that.
  EXPECT_LT(number(g, "rmse_ut"), 2.2);
  const JsonValue* hyper = g.find("hyper");
  ASSERT_NE(hyper, nullptr);
  for (const char* k : {"kernel", "signal_sd_ut", "length_scale_m", "noise_sd_ut", "calibration_sd_ut"})
    EXPECT_NE(hyper->find(k), nullptr) << k;
}

TEST(Cli, MapTestTakesAProjectAndRefusesBadSpans) {
  const std::string demo = (demo_dir() / "demo.lodestone").string();
  const CliRun r = cli("map-test " + demo + " --site House --test " + demo + " --method idw --cell 1 --json");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_GT(number(lodestone::parse_json(r.out, "map-test"), "n"), 10);
  const CliRun bad = cli("map-test " + demo + " --test " + demo + " --db-span 0.6:0.5");
  EXPECT_EQ(bad.exit_code, 2) << bad.out;
  EXPECT_NE(bad.out.find("--db-span expects A:B"), std::string::npos) << bad.out;
}
