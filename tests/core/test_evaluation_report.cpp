// The report's content: the same numbers evaluate_fingerprints and evaluate_route give directly,
// Table X only where rooms exist, progress to the end, and the CSV carrying every column.
#include <gtest/gtest.h>

#include <sstream>

#include "io/csv_writer.h"
#include "report/evaluation_report.h"
#include "report/report_csv.h"
#include "sim/demo_site.h"

using namespace lodestone;

namespace {
const Project& demo() {
  static const Project p = [] {
    DemoOptions o;
    o.keep_raw_samples = false;
    o.walk_count = 1;
    return make_demo_project(o);
  }();
  return p;
}
size_t count_lines(const std::string& s) { return static_cast<size_t>(std::count(s.begin(), s.end(), '\n')); }
}  // namespace

TEST(EvaluationReport, HoldsTheNumbersOfTheEvaluations) {
  ReportSettings st;
  st.sigma_ut = 2.5;
  st.protocol = Protocol::IncludeSelf;
  size_t last_done = 0, last_total = 0, calls = 0;
  const EvaluationReport rep = build_evaluation_report(demo(), st, [&](size_t d, size_t t, const std::string&) {
    EXPECT_GE(d, last_done);
    last_done = d;
    last_total = t;
    ++calls;
  });
  EXPECT_EQ(last_done, last_total);
  EXPECT_GT(calls, 6u);
  ASSERT_GE(rep.sites.size(), 1u);
  const SiteReport& house = rep.sites.front();
  const SiteData& sd = demo().sites[house.site_index];
  EXPECT_EQ(house.name, sd.site.name);
  const FingerprintDb db(sd.fingerprints, sd.site);
  EXPECT_EQ(house.fingerprints, db.size());
  ASSERT_TRUE(house.table_x.has_value());
  EXPECT_GE(house.rooms, 2u);
  for (ComponentSet set : kAllComponentSets) {
    LocalizerParams p;
    p.model.components = set;
    p.model.sigma_ut = 2.5;
    const auto i = static_cast<size_t>(component_set_index(set));
    const auto ix = evaluate_fingerprints(db, p, Protocol::IncludeSelf, false);
    const auto x = evaluate_fingerprints(db, p, Protocol::IncludeSelf, true);
    ASSERT_TRUE(house.table_ix.columns[i]);
    EXPECT_DOUBLE_EQ(house.table_ix.columns[i]->summary.mean_m, ix.summary.mean_m);
    EXPECT_DOUBLE_EQ(house.table_x->columns[i]->summary.mean_m, x.summary.mean_m);
    EXPECT_DOUBLE_EQ(house.table_ix.columns[i]->summary.within_1m_pct, ix.summary.within_1m_pct);
  }
  ASSERT_EQ(house.routes.size(), sd.walks.size());
  const RouteReport& r = house.routes.front();
  LocalizerParams p;
  p.model.components = ComponentSet::XYZ;
  p.model.sigma_ut = 2.5;
  RouteOptions ro;
  ro.room_known = true;
  const auto direct = evaluate_route(db, p, sd.walks.front(), sd.site, ro);
  ASSERT_TRUE(r.table.room_known[2].result);
  EXPECT_DOUBLE_EQ(r.table.room_known[2].result->summary.mean_m, direct.summary.mean_m);
  EXPECT_FALSE(r.profile.points.empty());
  EXPECT_TRUE(r.profile.mean_xyz_correlation.has_value());
}

TEST(EvaluationReport, CsvHasOneRowPerColumnWithItsSettings) {
  ReportSettings st;
  st.site = demo().sites.front().site.name;
  const EvaluationReport rep = build_evaluation_report(demo(), st);
  ASSERT_EQ(rep.sites.size(), 1u);
  std::ostringstream out;
  write_report_csv(out, rep);
  const std::string csv = out.str();
  const SiteReport& s = rep.sites.front();
  EXPECT_EQ(count_lines(csv), 1 + 3 + (s.table_x ? 3 : 0) + 6 * s.routes.size());
  EXPECT_EQ(csv.rfind("site,table,route,components,room_known,protocol,sigma_ut", 0), 0u);
  const std::string mean = csv_number(s.table_ix.columns[2]->summary.mean_m);
  EXPECT_NE(csv.find(s.name + ",IX,,xyz,false,loo,2,mean,,"), std::string::npos) << csv;
  EXPECT_NE(csv.find("," + mean + ","), std::string::npos);
  std::ostringstream cdf;
  write_report_cdf_csv(cdf, rep);
  size_t points = 0;
  for (const auto& c : s.table_ix.columns) points += c ? c->summary.n : 0;
  for (const auto& c : s.table_x->columns) points += c ? c->summary.n : 0;
  for (const auto& r : s.routes)
    for (const auto* cols : {&r.table.global, &r.table.room_known})
      for (const auto& c : *cols) points += c.result ? c.result->summary.n : 0;
  EXPECT_EQ(count_lines(cdf.str()), 1 + points);
}

TEST(EvaluationReport, BadRequestsSayWhy) {
  ReportSettings st;
  st.site = "Nowhere";
  EXPECT_THROW(build_evaluation_report(demo(), st), std::invalid_argument);
  EXPECT_THROW(build_evaluation_report(Project{}, ReportSettings{}), std::invalid_argument);
  ReportSettings bad;
  bad.sigma_ut = 0;
  EXPECT_THROW(build_evaluation_report(demo(), bad), std::invalid_argument);
}
