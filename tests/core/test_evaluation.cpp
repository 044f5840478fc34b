// Tables IX/X evaluation on the demo site, protocols and the summary statistics.
#include <gtest/gtest.h>

#include "fingerprint/evaluation.h"
#include "sim/demo_site.h"

using namespace lodestone;

TEST(Evaluation, SummaryOfKnownErrors) {
  const std::vector<double> e = {0.5, 1.0, 2.0, 4.0, 10.0};
  const std::vector<char> room = {1, 1, 0, 1, 0};
  const ErrorSummary s = summarize_errors(e, &room);
  EXPECT_EQ(s.n, 5u);
  EXPECT_DOUBLE_EQ(s.mean_m, 3.5);
  EXPECT_DOUBLE_EQ(s.median_m, 2.0);
  EXPECT_DOUBLE_EQ(s.p90_m, 7.6);  // 4 + 0.6 * (10 - 4)
  EXPECT_DOUBLE_EQ(s.min_m, 0.5);
  EXPECT_DOUBLE_EQ(s.max_m, 10.0);
  EXPECT_DOUBLE_EQ(s.within_1m_pct, 40.0);
  EXPECT_DOUBLE_EQ(*s.room_pct, 60.0);
  EXPECT_FALSE(summarize_errors(e, nullptr).room_pct.has_value());
}

class DemoEvaluation : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    DemoOptions o;
    o.keep_raw_samples = false;
    o.walk_count = 1;
    house_ = new SiteData(make_demo_house(o));
    db_ = new FingerprintDb(house_->fingerprints, house_->site);
  }
  static void TearDownTestSuite() {
    delete db_;
    delete house_;
  }
  static SiteData* house_;
  static FingerprintDb* db_;
};
SiteData* DemoEvaluation::house_ = nullptr;
FingerprintDb* DemoEvaluation::db_ = nullptr;

TEST_F(DemoEvaluation, MoreComponentsLocalizeBetterAsInTableIX) {
  double mean[3];
  int i = 0;
  for (auto set : {ComponentSet::F, ComponentSet::HZ, ComponentSet::XYZ}) {
    LocalizerParams p;
    p.model.components = set;
    const auto r = evaluate_fingerprints(*db_, p, Protocol::LeaveOneOut, false);
    EXPECT_EQ(r.summary.n, db_->size());
    ASSERT_TRUE(r.summary.room_pct.has_value());
    mean[i++] = r.summary.mean_m;
  }
  EXPECT_GT(mean[0], mean[2]);
  // Always answering the centroid of the house is the baseline a working kernel must beat.
  Point2 c{0, 0};
  for (size_t i = 0; i < db_->size(); ++i) c = {c.x + db_->x(i) / db_->size(), c.y + db_->y(i) / db_->size()};
  double baseline = 0;
  for (size_t i = 0; i < db_->size(); ++i) baseline += distance(c, db_->position(i)) / db_->size();
  EXPECT_LT(mean[2], baseline);
}

TEST_F(DemoEvaluation, RoomKnownIsBetterAsInTableX) {
  LocalizerParams p;
  const auto global = evaluate_fingerprints(*db_, p, Protocol::LeaveOneOut, false);
  const auto room = evaluate_fingerprints(*db_, p, Protocol::LeaveOneOut, true);
  EXPECT_LT(room.summary.mean_m, global.summary.mean_m);
  EXPECT_GT(*room.summary.room_pct, 90.0);
}

TEST_F(DemoEvaluation, IncludeSelfIsOptimistic) {
  LocalizerParams p;
  p.model.components = ComponentSet::XYZ;
  const auto loo = evaluate_fingerprints(*db_, p, Protocol::LeaveOneOut, false);
  const auto self = evaluate_fingerprints(*db_, p, Protocol::IncludeSelf, false);
  EXPECT_LT(self.summary.mean_m, loo.summary.mean_m);
}

TEST_F(DemoEvaluation, RouteOfADemoWalk) {
  LocalizerParams p;
  p.model.components = ComponentSet::HZ;  // the walker turns: heading-invariant components
  RouteOptions o;
  o.every_s = 1.0;
  const auto r = evaluate_route(*db_, p, house_->walks.front(), house_->site, o);
  EXPECT_GT(r.summary.n, 10u);
  EXPECT_LT(r.summary.mean_m, 5.0);
  o.room_known = true;
  const auto rk = evaluate_route(*db_, p, house_->walks.front(), house_->site, o);
  EXPECT_LT(rk.summary.mean_m, r.summary.mean_m);
}

TEST(Evaluation, RejectsDegenerateDatabases) {
  FingerprintDb one;
  one.add({0, 0}, -1, compute_components(Vec3(0, 0, 50)));
  EXPECT_THROW(evaluate_fingerprints(one, {}, Protocol::LeaveOneOut, false), std::invalid_argument);
  EXPECT_NO_THROW(evaluate_fingerprints(one, {}, Protocol::IncludeSelf, false));
  EXPECT_THROW(evaluate_fingerprints(one, {}, Protocol::IncludeSelf, true), std::invalid_argument);
}
