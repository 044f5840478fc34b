// FingerprintTableModel: model invariants (QAbstractItemModelTester) across site switches and
// project replacement, and cell values equal to the core fingerprints.
#include <QAbstractItemModelTester>
#include <QSignalSpy>
#include <QtTest>

#include "demo_fixture.h"
#include "fingerprint_table_model.h"
#include "project_model.h"

using lodestone::models::FingerprintTableModel;
using lodestone::models::ProjectModel;

class TestFingerprintTableModel : public QObject {
  Q_OBJECT

 private slots:
  void passesModelTester() {
    ProjectModel project;
    FingerprintTableModel model(&project);
    QAbstractItemModelTester tester(&model, QAbstractItemModelTester::FailureReportingMode::QtTest);
    QCOMPARE(model.rowCount(), 0);
    project.setProject(lodestone::testing::demoProject());
    project.setCurrentSiteIndex(1);
    project.setCurrentSiteIndex(0);
    project.setProject(lodestone::Project{});
    QCOMPARE(model.rowCount(), 0);
  }

  void valuesMatchCore() {
    ProjectModel project;
    project.setProject(lodestone::testing::demoProject());
    FingerprintTableModel model(&project);
    const auto& fps = lodestone::testing::demoProject().sites[0].fingerprints;
    QCOMPARE(model.rowCount(), static_cast<int>(fps.size()));
    QCOMPARE(model.columnCount(), static_cast<int>(FingerprintTableModel::ColumnCount));
    for (int row : {0, 17, static_cast<int>(fps.size()) - 1}) {
      const auto& fp = fps[static_cast<size_t>(row)];
      auto raw = [&](int col) { return model.index(row, col).data(FingerprintTableModel::RawValueRole); };
      QCOMPARE(raw(FingerprintTableModel::X).toDouble(), fp.position.x);
      QCOMPARE(raw(FingerprintTableModel::Y).toDouble(), fp.position.y);
      QCOMPARE(raw(FingerprintTableModel::F).toDouble(), fp.mean[static_cast<int>(lodestone::Component::F)]);
      QCOMPARE(raw(FingerprintTableModel::StdF).toDouble(),
               fp.stddev[static_cast<int>(lodestone::Component::F)]);
      QCOMPARE(model.index(row, FingerprintTableModel::Room).data().toString(), QString::fromStdString(fp.room));
      QCOMPARE(model.index(row, FingerprintTableModel::Samples).data().toInt(), fp.sample_count);
      QCOMPARE(model.index(row, FingerprintTableModel::F).data().toString(),
               QString::number(fp.mean[static_cast<int>(lodestone::Component::F)], 'f', 1));
      QCOMPARE(model.index(row, 0).data(FingerprintTableModel::PositionRole).toPointF(),
               QPointF(fp.position.x, fp.position.y));
    }
    QCOMPARE(model.headerData(FingerprintTableModel::F, Qt::Horizontal).toString(), QString::fromUtf8("F [µT]"));
  }

  void siteSwitchIsOneReset() {
    ProjectModel project;
    project.setProject(lodestone::testing::demoProject());
    FingerprintTableModel model(&project);
    QSignalSpy aboutToReset(&model, &QAbstractItemModel::modelAboutToBeReset);
    QSignalSpy reset(&model, &QAbstractItemModel::modelReset);
    project.setCurrentSiteIndex(1);
    QCOMPARE(aboutToReset.count(), 1);
    QCOMPARE(reset.count(), 1);
    QCOMPARE(model.rowCount(), static_cast<int>(lodestone::testing::demoProject().sites[1].fingerprints.size()));
  }
};

QTEST_GUILESS_MAIN(TestFingerprintTableModel)
#include "test_fingerprint_table_model.moc"
