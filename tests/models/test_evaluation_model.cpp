// EvaluationModel: every cell equals core evaluate_fingerprints on the demo house for the chosen
// protocol, room knowledge and sigma; the CDF is a proper distribution; settings coalesce.
#include <cmath>

#include <QAbstractItemModelTester>
#include <QSignalSpy>
#include <QtTest>

#include "demo_fixture.h"
#include "evaluation_model.h"
#include "fingerprint/evaluation.h"
#include "fingerprint/fingerprint_db.h"
#include "project_model.h"

using lodestone::models::EvaluationModel;
using lodestone::models::ProjectModel;

namespace {

lodestone::EvaluationResult coreResult(lodestone::ComponentSet set, lodestone::Protocol protocol,
                                       bool roomKnown, double sigma) {
  const auto& sd = lodestone::testing::demoProject().sites[0];
  const lodestone::FingerprintDb db(sd.fingerprints, sd.site);
  lodestone::LocalizerParams params;
  params.model.components = set;
  params.model.sigma_ut = sigma;
  return lodestone::evaluate_fingerprints(db, params, protocol, roomKnown);
}

double cell(const EvaluationModel& m, int row, int column) {
  return m.index(row, column).data(EvaluationModel::RawValueRole).toDouble();
}

}  // namespace

class TestEvaluationModel : public QObject {
  Q_OBJECT

 private slots:
  void passesModelTester() {
    ProjectModel project;
    EvaluationModel model(&project);
    QAbstractItemModelTester tester(&model, QAbstractItemModelTester::FailureReportingMode::QtTest);
    QVERIFY(!model.errorString().isEmpty());  // no site yet
    project.setProject(lodestone::testing::demoProject());
    project.setCurrentSiteIndex(1);
    model.setRoomKnown(true);
    model.recompute();
    QCOMPARE(model.rowCount(), static_cast<int>(EvaluationModel::RowCount));
    QCOMPARE(model.columnCount(), 3);
  }

  void leaveOneOutMatchesCore() {
    ProjectModel project;
    project.setProject(lodestone::testing::demoProject());
    EvaluationModel model(&project);
    QVERIFY2(model.errorString().isEmpty(), qPrintable(model.errorString()));
    const auto f = coreResult(lodestone::ComponentSet::F, lodestone::Protocol::LeaveOneOut, false, 2.0);
    QCOMPARE(cell(model, EvaluationModel::Mean, 0), f.summary.mean_m);
    QCOMPARE(cell(model, EvaluationModel::Median, 0), f.summary.median_m);
    QCOMPARE(cell(model, EvaluationModel::P90, 0), f.summary.p90_m);
    QCOMPARE(cell(model, EvaluationModel::Max, 0), f.summary.max_m);
    QCOMPARE(cell(model, EvaluationModel::Within1m, 0), f.summary.within_1m_pct);
    QCOMPARE(cell(model, EvaluationModel::RoomCorrect, 0), *f.summary.room_pct);
    QCOMPARE(model.index(EvaluationModel::Mean, 0).data().toString(), QString::number(f.summary.mean_m, 'f', 2));
    const auto xyz = coreResult(lodestone::ComponentSet::XYZ, lodestone::Protocol::LeaveOneOut, false, 2.0);
    QCOMPARE(cell(model, EvaluationModel::Mean, 2), xyz.summary.mean_m);
    // The paper's Table IX trend: three components localize better than intensity alone.
    QVERIFY2(xyz.summary.mean_m < f.summary.mean_m, "XYZ should beat F on the demo house");
  }

  void settingsRecomputeOnceAndMatchCore() {
    ProjectModel project;
    project.setProject(lodestone::testing::demoProject());
    EvaluationModel model(&project);
    QVERIFY(model.roomsAvailable());
    QSignalSpy results(&model, &EvaluationModel::resultsChanged);
    model.setProtocol(EvaluationModel::Protocol::IncludeSelf);
    model.setRoomKnown(true);
    model.setSigma(1.0);
    QVERIFY(results.wait(5000));
    QCOMPARE(results.count(), 1);  // three settings, one evaluation
    const auto hz = coreResult(lodestone::ComponentSet::HZ, lodestone::Protocol::IncludeSelf, true, 1.0);
    QCOMPARE(cell(model, EvaluationModel::Mean, 1), hz.summary.mean_m);
    QCOMPARE(cell(model, EvaluationModel::Min, 1), hz.summary.min_m);
    // Room known: "Room correct" is N/A (every estimate is in the true room), as Routes and the report say.
    QCOMPARE(model.index(EvaluationModel::RoomCorrect, 1).data().toString(), QStringLiteral("N/A"));
    QVERIFY(std::isnan(cell(model, EvaluationModel::RoomCorrect, 1)));
    model.setSigma(-3.0);  // rejected
    QCOMPARE(model.sigma(), 1.0);
  }

  void cdfIsADistribution() {
    ProjectModel project;
    project.setProject(lodestone::testing::demoProject());
    EvaluationModel model(&project);
    for (int c = 0; c < 3; ++c) {
      const QList<QPointF> pts = model.cdf(c);
      const auto* r = model.result(c);
      QVERIFY(r);
      QCOMPARE(pts.size(), static_cast<qsizetype>(2 * r->errors_m.size() + 1));
      for (qsizetype i = 1; i < pts.size(); ++i) {
        QVERIFY(pts[i].x() >= pts[i - 1].x());
        QVERIFY(pts[i].y() >= pts[i - 1].y());
      }
      QCOMPARE(pts.back().y(), 100.0);
      QCOMPARE(pts.back().x(), r->summary.max_m);
    }
  }

  void headersNameTheComponents() {
    ProjectModel project;
    project.setProject(lodestone::testing::demoProject());
    EvaluationModel model(&project);
    QCOMPARE(model.headerData(0, Qt::Horizontal).toString(), QStringLiteral("F"));
    // The demo fingerprints carry gravity, so HZ is the tilt-compensated pair.
    QCOMPARE(model.headerData(1, Qt::Horizontal).toString(), QStringLiteral("H, Z"));
    QCOMPARE(model.headerData(2, Qt::Horizontal).toString(), QStringLiteral("X', Y', Z'"));
    QCOMPARE(model.headerData(EvaluationModel::Mean, Qt::Vertical).toString(), QStringLiteral("Mean [m]"));
  }
};

QTEST_GUILESS_MAIN(TestEvaluationModel)
#include "test_evaluation_model.moc"
