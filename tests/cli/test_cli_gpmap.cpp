// lodestone-cli's GP-map verbs end to end: survey-plan (coverage and suggestions), changes (the
// demo's moved cabinet, a real walk against its own first half, the JSON contract) and
// export --grid gp (every format, the walkable grid), and their clear failures.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

#include "io/json_reader.h"
#include "sim/demo_site.h"

namespace fs = std::filesystem;
using lodestone::JsonValue;

namespace {

struct CliRun {
  int exit_code = -1;
  std::string out;  // stdout (stderr with merge_stderr)
};

CliRun cli(const std::string& args, bool merge_stderr = true) {
  const std::string cmd = std::string(LODESTONE_CLI) + " " + args + (merge_stderr ? " 2>&1" : " 2>/dev/null");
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
    fs::path d = fs::temp_directory_path() / ("lodestone-cli-gpmap-test-" + std::to_string(::getpid()));
    fs::create_directories(d);
    return d;
  }();
  return dir;
}

// The demo project, made once for the suite.
const std::string& demo() {
  static const std::string path = [] {
    const fs::path d = work_dir() / "demo";
    const CliRun r = cli("demo --out " + d.string());
    EXPECT_EQ(r.exit_code, 0) << r.out;
    return "'" + (d / "demo.lodestone").string() + "'";
  }();
  return path;
}

// The house's fingerprints as a fingerprint CSV (a database without rooms).
const fs::path& house_csv() {
  static const fs::path path = [] {
    const fs::path p = work_dir() / "house.csv";
    const CliRun r = cli("export " + demo() + " --format csv -o " + p.string());
    EXPECT_EQ(r.exit_code, 0) << r.out;
    return p;
  }();
  return path;
}

JsonValue json_of(const std::string& args) {
  const CliRun r = cli(args, false);
  EXPECT_EQ(r.exit_code, 0) << args << "\n" << r.out;
  return lodestone::parse_json(r.out, args);
}

double number(const JsonValue& v, const char* key) {
  const JsonValue* m = v.find(key);
  EXPECT_NE(m, nullptr) << key;
  if (!m || !m->number()) return std::nan("");
  return *m->number();
}

std::string slurp(const fs::path& p) {
  std::ifstream f(p);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

lodestone::Point2 centre_of(const lodestone::Polygon& r) {
  lodestone::Point2 c{0, 0};
  for (const auto& p : r) c = {c.x + p.x / static_cast<double>(r.size()), c.y + p.y / static_cast<double>(r.size())};
  return c;
}

TEST(CliGpMap, SurveyPlanOfTheSurveyedHouseAndOfHalfOfIt) {
  const JsonValue full = json_of("survey-plan " + demo() + " --json");
  for (const char* k : {"coverage_pct", "cells_measured", "cells_walkable", "target_sd_ut", "component", "hyper", "suggestions"})
    EXPECT_NE(full.find(k), nullptr) << k;
  EXPECT_EQ(number(full, "cells_walkable"), 217);
  EXPECT_EQ(number(full, "cells_measured"), 217);
  EXPECT_GT(number(full, "coverage_pct"), 95);
  ASSERT_NE(full.find("suggestions")->array(), nullptr);
  EXPECT_TRUE(full.find("suggestions")->array()->empty());

  // Every other fingerprint of the house as a fingerprint CSV (no rooms: the walkable area is
  // within 2 m of a fingerprint): the plan asks for unmeasured cells, the least known first.
  const fs::path half = work_dir() / "half.csv";
  std::ifstream in(house_csv());
  std::ofstream out(half);
  std::string line;
  for (int i = 0; std::getline(in, line); ++i)
    if (i == 0 || i % 2 == 1) out << line << "\n";
  out.close();
  const JsonValue p = json_of("survey-plan " + half.string() + " --count 4 --target-sd 0.8 --json");
  EXPECT_EQ(number(p, "cells_measured"), 109);
  EXPECT_GT(number(p, "cells_walkable"), 217);   // the cells between and around the fingerprints
  EXPECT_LT(number(p, "coverage_pct"), 90);
  const auto& sug = *p.find("suggestions")->array();
  ASSERT_EQ(sug.size(), 4u);
  for (size_t i = 0; i < sug.size(); ++i) {
    const double x = number(sug[i], "x"), y = number(sug[i], "y"), sd = number(sug[i], "sd_ut");
    EXPECT_GT(sd, 0.8);
    // Cell centres of the 1 m grid, not a kept fingerprint's cell (every other one of a row).
    EXPECT_NEAR(std::fmod(x + 100, 1.0), 0.5, 1e-9);
    EXPECT_NEAR(std::fmod(y + 100, 1.0), 0.5, 1e-9);
    for (size_t j = 0; j < i; ++j)
      EXPECT_GE(std::hypot(x - number(sug[j], "x"), y - number(sug[j], "y")), 1.0 - 1e-9);
  }
  const CliRun text = cli("survey-plan " + half.string() + " --count 2");
  EXPECT_EQ(text.exit_code, 0) << text.out;
  EXPECT_NE(text.out.find("walkable cells known to 1.50 uT"), std::string::npos) << text.out;
}

TEST(CliGpMap, ChangesFindsTheMovedCabinetAndNothingElse) {
  const lodestone::DemoCabinetMove move = lodestone::demo_cabinet_move();
  const lodestone::Point2 was = centre_of(move.old_rect), is = centre_of(move.new_rect);
  const JsonValue r =
      json_of("changes " + demo() + " --site House --walk " + demo() + " --walk-site 'House (re-survey)' --json");
  for (const char* k : {"n", "flagged_pct", "offset_ut", "regions", "min_readings", "hyper"})
    EXPECT_NE(r.find(k), nullptr) << k;
  EXPECT_EQ(number(r, "n"), 220);
  EXPECT_EQ(number(r, "min_readings"), 1);   // fingerprints: one flagged cell is a region
  EXPECT_LT(number(r, "flagged_pct"), 3);
  const auto& regions = *r.find("regions")->array();
  int near_old = 0, near_new = 0;
  for (const JsonValue& g : regions) {
    for (const char* k : {"x", "y", "radius_m", "max_abs_z", "mean_delta_ut", "n"}) EXPECT_NE(g.find(k), nullptr) << k;
    const lodestone::Point2 c{number(g, "x"), number(g, "y")};
    const double d_old = lodestone::distance(c, was), d_new = lodestone::distance(c, is);
    EXPECT_LT(std::min(d_old, d_new), 2.0) << c.x << ", " << c.y;
    near_old += d_old < 2.0;
    near_new += d_new < 2.0;
    EXPECT_GT(number(g, "max_abs_z"), 3);
  }
  EXPECT_GE(near_old, 1);
  EXPECT_GE(near_new, 1);
  // The house against itself (its last site is the re-survey; --walk-site names the house).
  const JsonValue same = json_of("changes " + demo() + " --site House --walk " + demo() + " --walk-site House --json");
  EXPECT_EQ(number(same, "flagged_pct"), 0);
  EXPECT_TRUE(same.find("regions")->array()->empty());
}

TEST(CliGpMap, ChangesOfARealWalkAgainstItsFirstHalf) {
  const std::string eight = std::string(LODESTONE_DATASETS) + "/kok-solin-1d-magslam/eight.csv";
  const JsonValue r = json_of("changes " + eight + " --db-span 0:0.5 --walk " + eight + " --walk-span 0.5:1 --json");
  EXPECT_GT(number(r, "n"), 150);
  EXPECT_EQ(number(r, "min_readings"), 2);
  // The building did not change between the halves: the map's band holds nearly every reading.
  EXPECT_LE(number(r, "flagged_pct"), 2.0);
  EXPECT_LT(std::abs(number(r, "offset_ut")), 1.0);
  const JsonValue keep =
      json_of("changes " + eight + " --db-span 0:0.5 --walk " + eight + " --walk-span 0.5:1 --keep-offset --json");
  EXPECT_EQ(number(keep, "offset_ut"), 0);
  EXPECT_LE(number(keep, "flagged_pct"), 3.0);
}

TEST(CliGpMap, ExportGridInEveryFormat) {
  const fs::path csv = work_dir() / "grid.csv", geo = work_dir() / "grid.geojson", js = work_dir() / "grid.json";
  const CliRun c = cli("export " + demo() + " --grid gp --spacing 0.5 --format csv -o " + csv.string());
  ASSERT_EQ(c.exit_code, 0) << c.out;
  EXPECT_NE(c.out.find("868 grid points of House"), std::string::npos) << c.out;
  std::istringstream rows(slurp(csv));
  std::string line;
  std::getline(rows, line);
  EXPECT_EQ(line, "x_m,y_m,F_mean_uT,F_sd_uT,V_mean_uT,V_sd_uT,H_mean_uT,H_sd_uT");
  int n = 0;
  while (std::getline(rows, line)) {
    ++n;
    std::istringstream fields(line);
    std::string f;
    std::vector<double> v;
    while (std::getline(fields, f, ',')) v.push_back(std::stod(f));
    ASSERT_EQ(v.size(), 8u) << line;
    EXPECT_GT(v[2], 20);   // the demo house's F: 26-62 uT at its fingerprints
    EXPECT_LT(v[2], 75);
    for (int k : {3, 5, 7}) {
      EXPECT_GT(v[k], 0);
      EXPECT_LT(v[k], 10);
    }
  }
  // 14 x 16 m less 7 m^2 of obstacles, 4 points per m^2.
  EXPECT_EQ(n, 868);

  ASSERT_EQ(cli("export " + demo() + " --grid gp --spacing 1 --format geojson -o " + geo.string()).exit_code, 0);
  const JsonValue g = lodestone::parse_json(slurp(geo), "geojson");
  EXPECT_EQ(*g.find("lodestone")->find("coordinates")->string(), "wgs84");
  const auto& features = *g.find("features")->array();
  ASSERT_EQ(features.size(), 217u);
  const JsonValue& props = *features[0].find("properties");
  for (const char* k : {"x_m", "y_m", "F_mean_uT", "F_sd_uT", "V_mean_uT", "H_sd_uT"}) EXPECT_NE(props.find(k), nullptr) << k;
  const auto& lonlat = *features[0].find("geometry")->find("coordinates")->array();
  EXPECT_NEAR(*lonlat[1].number(), 51.1775, 0.001);
  // At 1 m the grid points are the fingerprints' cells: the map's mean there is the fingerprint's F
  // smoothed (measured: 0.21 uT apart on average; a wrong layer or position is off by many uT).
  std::map<std::pair<double, double>, double> fp_f;
  std::istringstream fps(slurp(house_csv()));
  std::getline(fps, line);
  while (std::getline(fps, line)) {
    std::istringstream fields(line);
    std::vector<std::string> f;
    std::string cell;
    while (std::getline(fields, cell, ',')) f.push_back(cell);
    fp_f[{std::stod(f[1]), std::stod(f[2])}] = std::stod(f[8]);   // x_m, y_m, F_uT
  }
  double sum_dev = 0;
  for (const JsonValue& ft : features) {
    const JsonValue& pr = *ft.find("properties");
    const auto it = fp_f.find({number(pr, "x_m"), number(pr, "y_m")});
    ASSERT_NE(it, fp_f.end());
    sum_dev += std::abs(number(pr, "F_mean_uT") - it->second);
  }
  EXPECT_LT(sum_dev / static_cast<double>(features.size()), 0.5);

  ASSERT_EQ(cli("export " + demo() + " --site Street --grid gp --format json -o " + js.string()).exit_code, 0);
  const JsonValue j = lodestone::parse_json(slurp(js), "json");
  EXPECT_EQ(*j.find("format")->string(), "lodestone-field-grid");
  EXPECT_EQ(number(j, "spacing_m"), 0.5);
  EXPECT_EQ(j.find("points")->array()->size(), 300u);   // 5 x 15 m
  EXPECT_EQ(j.find("components")->array()->size(), 3u);
}

TEST(CliGpMap, ClearErrorsOnBadInput) {
  CliRun r = cli("export " + demo() + " --spacing 1 --format csv -o " + (work_dir() / "x.csv").string());
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.out.find("--spacing needs --grid gp"), std::string::npos) << r.out;
  r = cli("export " + demo() + " --grid idw --format csv -o " + (work_dir() / "x.csv").string());
  EXPECT_EQ(r.exit_code, 2) << r.out;
  r = cli("survey-plan " + demo() + " --target-sd 0");
  EXPECT_EQ(r.exit_code, 2) << r.out;
  r = cli("changes " + demo() + " --walk " + demo() + " --threshold -1");
  EXPECT_EQ(r.exit_code, 2) << r.out;
  r = cli("changes " + demo() + " --walk " + demo() + " --walk-span 0:0.5");
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.out.find("apply to walks"), std::string::npos) << r.out;
  // A database of two fingerprints makes no map: a sentence, exit 1, no NaN.
  const fs::path two = work_dir() / "two.csv";
  {
    std::ifstream in(house_csv());
    std::ofstream out(two);
    std::string line;
    for (int i = 0; i < 3 && std::getline(in, line); ++i) out << line << "\n";
  }
  r = cli("changes " + two.string() + " --walk " + demo());
  EXPECT_EQ(r.exit_code, 1) << r.out;
  EXPECT_NE(r.out.find("at least 3 readings"), std::string::npos) << r.out;
  // Without a map the plan still spreads the next cells, with no sd (null, never NaN).
  const JsonValue p = json_of("survey-plan " + two.string() + " --json");
  EXPECT_EQ(number(p, "coverage_pct"), 0);
  EXPECT_TRUE(p.find("hyper")->is_null());
  ASSERT_FALSE(p.find("suggestions")->array()->empty());
  EXPECT_TRUE((*p.find("suggestions")->array())[0].find("sd_ut")->is_null());
}

}  // namespace
