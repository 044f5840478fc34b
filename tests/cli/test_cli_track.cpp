// `lodestone-cli track` on the real Kok-Solin walks: the map from the first half of each walk, the
// second half tracked with truth-noise odometry. The bounds are ones a filter that ignores the map
// (dead reckoning) or one that never converges fails; the measured values are in the closing note
// and docs/cli/track.md. Also the JSON contract, the track CSV, --global, and the clear failures.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "cli_run.h"
#include "io/json_reader.h"

namespace fs = std::filesystem;
using lodestone::JsonValue;
using lodestone::test::CliRun;
using lodestone::test::cli_work_dir;
using lodestone::test::run_cli;

namespace {

std::string dataset(const char* name) { return std::string(LODESTONE_DATASETS) + "/kok-solin-1d-magslam/" + name; }

JsonValue track_json(const std::string& walk, const std::string& extra) {
  const std::string w = dataset(walk.c_str());
  const CliRun r = run_cli("track " + w + " --db " + w + " --db-span 0:0.5 --span 0.5:1 --odometry truth-noise --json " + extra);
  EXPECT_EQ(r.exit_code, 0) << r.out;
  return lodestone::parse_json(r.out, "track --json");
}

double num(const JsonValue& v, const char* key) {
  const JsonValue* x = v.find(key);
  return x && x->number() ? *x->number() : std::nan("");
}

TEST(CliTrack, JsonContractOnTheSquare) {
  if (!fs::exists(dataset("square.csv"))) GTEST_SKIP() << "Kok-Solin dataset not present";
  const JsonValue v = track_json("square.csv", "--seed 1");
  for (const char* k : {"n", "mean_m", "median_m", "p90_m", "min_m", "max_m", "within_1m_pct", "converged_s",
                        "lost_events", "particles", "steps_per_s", "odometry_mean_m", "odometry", "map", "components", "seed"})
    EXPECT_NE(v.find(k), nullptr) << k;
  EXPECT_EQ(*v.find("odometry")->string(), "truth-noise");
  EXPECT_EQ(*v.find("map")->string(), "gp");
  EXPECT_EQ(*v.find("components")->string(), "f");
  EXPECT_EQ(num(v, "particles"), 2000);
  EXPECT_EQ(num(v, "seed"), 1);
  EXPECT_GT(num(v, "n"), 20);
}

// Known start, the protocol (median over seeds 1-3): each walk well under a metre (the
// reference filter: 0.15 / 0.16 / 0.66 m medians on square / eight / library; measured here 0.19 /
// 0.19 / 0.59 m) and better than dead reckoning on the same epochs.
TEST(CliTrack, KnownStartBeatsDeadReckoningOnEveryWalk) {
  for (const char* walk : {"square.csv", "eight.csv", "library.csv"}) {
    if (!fs::exists(dataset(walk))) GTEST_SKIP() << "Kok-Solin dataset not present";
    std::vector<double> medians, means, odo;
    for (int seed = 1; seed <= 3; ++seed) {
      const JsonValue v = track_json(walk, "--seed " + std::to_string(seed));
      medians.push_back(num(v, "median_m"));
      means.push_back(num(v, "mean_m"));
      odo.push_back(num(v, "odometry_mean_m"));
      EXPECT_TRUE(std::isfinite(num(v, "max_m"))) << walk;
    }
    for (auto* v : {&medians, &means, &odo}) std::sort(v->begin(), v->end());
    EXPECT_LT(medians[1], std::string(walk) == "library.csv" ? 1.0 : 0.35) << walk;
    EXPECT_LT(means[1], odo[1]) << walk;
  }
}

TEST(CliTrack, UnknownStartConverges) {
  if (!fs::exists(dataset("square.csv"))) GTEST_SKIP() << "Kok-Solin dataset not present";
  const JsonValue v = track_json("square.csv", "--global --seed 1");
  EXPECT_EQ(num(v, "particles"), 20000);
  const JsonValue* c = v.find("converged_s");
  ASSERT_TRUE(c && c->number()) << "never converged";
  EXPECT_LT(*c->number(), 30.0);
}

TEST(CliTrack, TrackCsvAndTextOutput) {
  if (!fs::exists(dataset("eight.csv"))) GTEST_SKIP() << "Kok-Solin dataset not present";
  const fs::path csv = cli_work_dir() / "eight-track.csv";
  const std::string w = dataset("eight.csv");
  const CliRun r = run_cli("track " + w + " --db " + w + " --db-span 0:0.5 --span 0.5:1 --odometry truth-noise --track '" +
                           csv.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NE(r.out.find("Tracking"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("odometry"), std::string::npos) << r.out;
  std::ifstream in(csv);
  std::string header, row;
  std::getline(in, header);
  EXPECT_EQ(header.rfind("t_s,x_m,y_m,spread_m,", 0), 0u) << header;
  int rows = 0;
  while (std::getline(in, row)) ++rows;
  EXPECT_GT(rows, 20);
}

TEST(CliTrack, ClearFailures) {
  if (!fs::exists(dataset("square.csv"))) GTEST_SKIP() << "Kok-Solin dataset not present";
  const std::string sq = dataset("square.csv");
  // No v, w columns in the Kok-Solin CSVs.
  const CliRun cols = run_cli("track " + sq + " --db " + sq + " --odometry columns");
  EXPECT_NE(cols.exit_code, 0);
  EXPECT_NE(cols.out.find("v"), std::string::npos) << cols.out;
  // No IMU either: no steps to detect.
  const CliRun pdr = run_cli("track " + sq + " --db " + sq + " --odometry pdr");
  EXPECT_NE(pdr.exit_code, 0);
  EXPECT_NE(pdr.out.find("accelerometer"), std::string::npos) << pdr.out;
  EXPECT_EQ(run_cli("track " + sq + " --db " + sq + " --map nearest").exit_code, 2);
  EXPECT_EQ(run_cli("track " + sq + " --db " + sq + " --particles 3").exit_code, 2);
  EXPECT_EQ(run_cli("track " + sq + " --db " + sq + " --components xyz").exit_code, 2);
}

}  // namespace
