// site_overlap on the demo: the house and its re-survey are the same floor, the house and the
// street are not (both frames start at (0, 0), which is what made their difference map look
// plausible); sites without rooms compare their surveyed cells.
#include <gtest/gtest.h>

#include "sim/demo_site.h"
#include "survey/site_overlap.h"

namespace lodestone {
namespace {

const Project& demo() {
  static const Project p = make_demo_project();
  return p;
}

TEST(SiteOverlap, TheDemoHouseAndItsResurveyAreOneFloorTheStreetIsNot) {
  const SiteData* house = demo().find_site("House");
  const SiteData* again = demo().find_site("House (re-survey)");
  const SiteData* street = demo().find_site("Street");
  ASSERT_TRUE(house && again && street);
  EXPECT_GT(site_overlap(*house, *again), 0.95);
  EXPECT_LT(site_overlap(*house, *street), kSameFloorOverlap);
  EXPECT_LT(site_overlap(*street, *house), kSameFloorOverlap);  // symmetric
  EXPECT_NEAR(site_overlap(*street, *street), 1.0, 1e-12);
}

TEST(SiteOverlap, SitesWithoutRoomsCompareTheirSurveyedCells) {
  SiteData a = *demo().find_site("House");
  a.site.rooms.clear();
  SiteData shifted = a;
  for (Fingerprint& fp : shifted.fingerprints) fp.position.x += 10.0;  // 14 m wide: 4 m of overlap
  EXPECT_NEAR(site_overlap(a, a), 1.0, 1e-12);
  EXPECT_LT(site_overlap(a, shifted), kSameFloorOverlap);
  EXPECT_GT(site_overlap(a, shifted), 0.05);
  SiteData empty;
  EXPECT_EQ(site_overlap(a, empty), 0.0);
}

}  // namespace
}  // namespace lodestone
