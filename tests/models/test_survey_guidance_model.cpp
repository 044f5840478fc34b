// SurveyGuidanceModel: the map confidence and the next cells to measure. A house whose living room
// was never surveyed is asked for cells in the living room, each at least 1 m from the others, the
// most uncertain first; measuring one raises the confidence and takes it off the list; a higher
// target sd counts more of the house as known; a site with no cells yet still gets suggestions.
#include <cmath>

#include <QSignalSpy>
#include <QtTest>

#include "demo_fixture.h"
#include "project_model.h"
#include "survey_guidance_model.h"

using lodestone::models::ProjectModel;
using lodestone::models::SurveyGuidanceModel;

namespace {

bool inLivingRoom(const QPointF& p) { return p.x() > 0 && p.x() < 7 && p.y() > 0 && p.y() < 7; }

lodestone::Project houseWithoutLivingRoom() {
  lodestone::Project p = lodestone::testing::demoProject();
  auto& fps = p.sites[0].fingerprints;
  std::erase_if(fps, [](const lodestone::Fingerprint& fp) {
    return inLivingRoom(QPointF(fp.position.x, fp.position.y));
  });
  return p;
}

}  // namespace

class TestSurveyGuidanceModel : public QObject {
  Q_OBJECT

 private slots:
  void fullySurveyedHouseIsMostlyKnown() {
    ProjectModel project;
    project.setProject(lodestone::testing::demoProject());
    SurveyGuidanceModel guidance(&project);
    QVERIFY2(guidance.hasMap(), qPrintable(guidance.mapMessage()));
    const int fps = static_cast<int>(lodestone::testing::demoProject().sites[0].fingerprints.size());
    QCOMPARE(guidance.cellsMeasured(), fps);
    QVERIFY(guidance.cellsWalkable() >= fps);
    QVERIFY2(guidance.coveragePct() > 90.0, qPrintable(QString::number(guidance.coveragePct())));
    QVERIFY(guidance.summary().contains(QStringLiteral("1.5")));
  }

  void unsurveyedRoomIsWhereTheNextCellsAre() {
    ProjectModel project;
    project.setProject(houseWithoutLivingRoom());
    SurveyGuidanceModel guidance(&project);
    QVERIFY2(guidance.hasMap(), qPrintable(guidance.mapMessage()));
    const double coverage = guidance.coveragePct();
    QVERIFY2(coverage < 80.0, qPrintable(QString::number(coverage)));  // a 7 x 7 m room of 14 x 16 is unknown
    const auto next = guidance.suggestions();
    QCOMPARE(next.size(), guidance.count());
    for (int i = 0; i < next.size(); ++i) {
      QVERIFY2(inLivingRoom(next[i].position), qPrintable(QStringLiteral("suggestion %1 at (%2, %3)")
                                                              .arg(i).arg(next[i].position.x()).arg(next[i].position.y())));
      QCOMPARE(next[i].room, QStringLiteral("Living room"));
      QVERIFY(next[i].sdUt > guidance.targetSd());
      if (i > 0) QVERIFY2(next[i].sdUt <= next[i - 1].sdUt + 1e-9, qPrintable(QStringLiteral("%1 after %2").arg(next[i].sdUt).arg(next[i - 1].sdUt)));
      for (int j = 0; j < i; ++j)
        QVERIFY(std::hypot(next[i].position.x() - next[j].position.x(), next[i].position.y() - next[j].position.y()) >=
                1.0 - 1e-9);
    }
    // Measuring the first suggestion: the guidance follows the capture.
    QSignalSpy spy(&guidance, &SurveyGuidanceModel::changed);
    lodestone::Fingerprint fp = lodestone::testing::demoProject().sites[0].fingerprints[0];
    fp.id = 0;
    fp.position = {next[0].position.x(), next[0].position.y()};
    QVERIFY(project.addFingerprint(0, fp) > 0);
    QVERIFY(spy.count() >= 1);
    QVERIFY(guidance.coveragePct() > coverage);
    for (const auto& s : guidance.suggestions()) QVERIFY(s.position != next[0].position);
    // A looser target counts more of the house as known.
    const double before = guidance.coveragePct();
    guidance.setTargetSd(4.0);
    QVERIFY(guidance.coveragePct() >= before);
  }

  void emptySiteStillGetsSuggestions() {
    lodestone::Project p = lodestone::testing::demoProject();
    p.sites[0].fingerprints.clear();
    p.sites[0].walks.clear();
    ProjectModel project;
    project.setProject(std::move(p));
    SurveyGuidanceModel guidance(&project);
    QVERIFY(!guidance.hasMap());
    QCOMPARE(guidance.coveragePct(), 0.0);
    QCOMPARE(guidance.cellsMeasured(), 0);
    QVERIFY(!guidance.mapMessage().isEmpty());
    QCOMPARE(guidance.suggestions().size(), guidance.count());
    for (const auto& s : guidance.suggestions()) QVERIFY(std::isnan(s.sdUt));
  }
};

QTEST_GUILESS_MAIN(TestSurveyGuidanceModel)
#include "test_survey_guidance_model.moc"
