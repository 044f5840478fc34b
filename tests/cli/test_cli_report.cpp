// `lodestone-cli report` end to end on the demo site: the PDF's text (pdftotext) carries the same
// Table IX, X and XI numbers as `evaluate --json` and `localize --json`, the CSV the same values at
// full precision, and bad requests fail with a message.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

#include "io/json_reader.h"

namespace fs = std::filesystem;
using lodestone::JsonValue;

namespace {

struct ProcessResult {
  int exit_code = -1;
  std::string out;
};

ProcessResult sh(const std::string& cmd) {
  ProcessResult r;
  FILE* p = popen((cmd + " 2>&1").c_str(), "r");
  if (!p) return r;
  std::array<char, 4096> buf{};
  size_t n = 0;
  while ((n = fread(buf.data(), 1, buf.size(), p)) > 0) r.out.append(buf.data(), n);
  const int status = pclose(p);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}
ProcessResult cli(const std::string& args) { return sh(std::string(LODESTONE_CLI) + " " + args); }

const fs::path& dir() {
  static const fs::path d = [] {
    fs::path p = fs::temp_directory_path() / ("lodestone-report-test-" + std::to_string(::getpid()));
    fs::create_directories(p);
    const ProcessResult r = cli("demo --out " + p.string());
    EXPECT_EQ(r.exit_code, 0) << r.out;
    return p;
  }();
  return d;
}
std::string project() { return (dir() / "demo.lodestone").string(); }

std::string fmt(double v, int decimals) {
  char b[32];
  std::snprintf(b, sizeof b, "%.*f", decimals, v);
  return b;
}

double num(const JsonValue& o, const char* key) {
  const JsonValue* v = o.find(key);
  EXPECT_TRUE(v && v->number()) << key;
  return v && v->number() ? *v->number() : 0.0;
}

// The whitespace-separated cells of the first line starting with `label` after `anchor` in text.
std::vector<std::string> row_after(const std::string& text, const std::string& anchor, const std::string& label) {
  const size_t a = text.find(anchor);
  if (a == std::string::npos) return {};
  std::istringstream in(text.substr(a));
  std::string line;
  while (std::getline(in, line)) {
    const size_t s = line.find_first_not_of(" \f\t");  // a page break puts a form feed first
    if (s == std::string::npos || line.compare(s, label.size(), label) != 0) continue;
    std::istringstream cells(line.substr(s + label.size()));
    std::vector<std::string> out;
    for (std::string c; cells >> c;) out.push_back(c);
    return out;
  }
  return {};
}

struct Expected {
  std::vector<std::string> mean, median, p90, min, max, within, room;
  void add(const JsonValue& r, bool room_known) {
    mean.push_back(fmt(num(r, "mean_m"), 2));
    median.push_back(fmt(num(r, "median_m"), 2));
    p90.push_back(fmt(num(r, "p90_m"), 2));
    min.push_back(fmt(num(r, "min_m"), 2));
    max.push_back(fmt(num(r, "max_m"), 2));
    within.push_back(fmt(num(r, "within_1m_pct"), 1));
    room.push_back(room_known ? "N/A" : fmt(num(r, "room_pct"), 1));
  }
};

void add_sets(Expected& e, const std::string& json_text, bool room_known) {
  const JsonValue j = lodestone::parse_json(json_text, "cli");
  const JsonValue* results = j.find("results");
  ASSERT_TRUE(results);
  for (const char* set : {"f", "hz", "xyz"}) {
    const JsonValue* r = results->find(set);
    ASSERT_TRUE(r) << set;
    e.add(*r, room_known);
  }
}

void expect_table(const std::string& text, const std::string& anchor, const Expected& e) {
  EXPECT_EQ(row_after(text, anchor, "mean [m]"), e.mean) << anchor;
  EXPECT_EQ(row_after(text, anchor, "median [m]"), e.median) << anchor;
  EXPECT_EQ(row_after(text, anchor, "p90 [m]"), e.p90) << anchor;
  EXPECT_EQ(row_after(text, anchor, "min [m]"), e.min) << anchor;
  EXPECT_EQ(row_after(text, anchor, "max [m]"), e.max) << anchor;
  EXPECT_EQ(row_after(text, anchor, "< 1 m [%]"), e.within) << anchor;
  EXPECT_EQ(row_after(text, anchor, "room [%]"), e.room) << anchor;
}

}  // namespace

TEST(CliReport, PdfHasTheNumbersOfEvaluateAndLocalize) {
  if (sh("command -v pdftotext").exit_code != 0) GTEST_SKIP() << "pdftotext (poppler-utils) is not installed";
  const fs::path pdf = dir() / "report.pdf", csv = dir() / "report.csv";
  const ProcessResult r = cli("report " + project() + " --site House -o " + pdf.string() + " --csv " + csv.string() + " --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  ASSERT_TRUE(fs::exists(pdf));
  {
    std::ifstream in(pdf, std::ios::binary);
    std::string magic(4, '\0');
    in.read(magic.data(), 4);
    EXPECT_EQ(magic, "%PDF");
  }
  const fs::path txt = dir() / "report.txt";
  const ProcessResult t = sh("pdftotext -layout " + pdf.string() + " " + txt.string());
  ASSERT_EQ(t.exit_code, 0) << t.out;
  std::ifstream tin(txt);
  const std::string text((std::istreambuf_iterator<char>(tin)), std::istreambuf_iterator<char>());
  // The settings every table is labelled with.
  EXPECT_NE(text.find("sigma 2.00"), std::string::npos);
  EXPECT_NE(text.find("protocol loo"), std::string::npos);
  EXPECT_NE(text.find("database House"), std::string::npos);
  EXPECT_NE(text.find("route Demo walk 1"), std::string::npos);

  Expected ix, x, xi;
  add_sets(ix, cli("evaluate " + project() + " --site House --json").out, false);
  add_sets(x, cli("evaluate " + project() + " --site House --room-known --json").out, true);
  const std::string walk = "--db " + project() + " --walk " + project() + " --site House --walk-name 'Demo walk 1' --json";
  add_sets(xi, cli("localize " + walk).out, false);
  {
    Expected known;
    add_sets(known, cli("localize " + walk + " --room-known").out, true);
    xi.mean.insert(xi.mean.end(), known.mean.begin(), known.mean.end());
    xi.median.insert(xi.median.end(), known.median.begin(), known.median.end());
    xi.p90.insert(xi.p90.end(), known.p90.begin(), known.p90.end());
    xi.min.insert(xi.min.end(), known.min.begin(), known.min.end());
    xi.max.insert(xi.max.end(), known.max.begin(), known.max.end());
    xi.within.insert(xi.within.end(), known.within.begin(), known.within.end());
    xi.room.insert(xi.room.end(), known.room.begin(), known.room.end());
  }
  expect_table(text, "Table IX. House", ix);
  expect_table(text, "Table X. House", x);
  expect_table(text, "Table XI. Route estimation, route Demo walk 1", xi);

  // The tracking table beside Table XI: its first column is what `track` says of the same walk
  // (the demo walk's accelerometer shows no steps, so both simulate the odometry from its truth).
  const JsonValue tj = lodestone::parse_json(
      cli("track " + project() + " --db " + project() + " --site House --walk-name 'Demo walk 1' --json").out, "track");
  EXPECT_EQ(*tj.find("odometry")->string(), "truth-noise");
  const std::string anchor = "Tracking of route Demo walk 1";
  const std::vector<std::string> mean = row_after(text, anchor, "mean [m]");
  ASSERT_EQ(mean.size(), 2u) << text.substr(text.find(anchor) == std::string::npos ? 0 : text.find(anchor), 800);
  EXPECT_EQ(mean[0], fmt(num(tj, "mean_m"), 2));
  EXPECT_EQ(row_after(text, anchor, "median [m]").at(0), fmt(num(tj, "median_m"), 2));
  EXPECT_EQ(mean[1], fmt(num(tj, "odometry_mean_m"), 2));
  EXPECT_LT(num(tj, "mean_m"), 1.0);

  // The CSV holds the unrounded values: Table IX's X'Y'Z' mean equals evaluate's to the last digit.
  std::ifstream cin(csv);
  std::string line, found;
  while (std::getline(cin, line))
    if (line.rfind("House,IX,,xyz,", 0) == 0) found = line;
  ASSERT_FALSE(found.empty());
  std::vector<std::string> f;
  std::stringstream ss(found);
  for (std::string c; std::getline(ss, c, ',');) f.push_back(c);
  ASSERT_GT(f.size(), 12u);
  const JsonValue j = lodestone::parse_json(cli("evaluate " + project() + " --site House --components xyz --json").out, "cli");
  EXPECT_DOUBLE_EQ(std::stod(f[11]), num(j, "mean_m"));
}

TEST(CliReport, CountsAreInTheRightNumber) {
  // The one-room street said "75 fingerprints in 1 rooms".
  if (sh("command -v pdftotext").exit_code != 0) GTEST_SKIP() << "pdftotext (poppler-utils) is not installed";
  const fs::path pdf = dir() / "street.pdf", txt = dir() / "street.txt";
  const ProcessResult r = cli("report " + project() + " --site Street -o " + pdf.string() + " --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  ASSERT_EQ(sh("pdftotext " + pdf.string() + " " + txt.string()).exit_code, 0);
  std::ifstream tin(txt);
  const std::string text((std::istreambuf_iterator<char>(tin)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("ngerprints in 1 room;"), std::string::npos) << text.substr(0, 2000);  // "fi" may be a ligature
  EXPECT_EQ(text.find("1 rooms"), std::string::npos);
}

TEST(CliReport, BadRequestsFailWithAMessage) {
  ProcessResult r = cli("report " + project());
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.out.find("-o FILE.pdf"), std::string::npos) << r.out;
  r = cli("report " + project() + " --site Nowhere -o " + (dir() / "x.pdf").string());
  EXPECT_EQ(r.exit_code, 1) << r.out;
  EXPECT_NE(r.out.find("Nowhere"), std::string::npos) << r.out;
  r = cli("report " + project() + " -o /nonexistent-dir/x.pdf --quiet");
  EXPECT_EQ(r.exit_code, 1) << r.out;
  EXPECT_NE(r.out.find("cannot write"), std::string::npos) << r.out;
}
