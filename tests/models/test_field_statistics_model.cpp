// FieldStatisticsModel: invariants and the Table VII-style standard deviations equal to core.
#include <QAbstractItemModelTester>
#include <QtTest>

#include "demo_fixture.h"
#include "field_statistics_model.h"
#include "project_model.h"

using lodestone::models::FieldStatisticsModel;
using lodestone::models::ProjectModel;

class TestFieldStatisticsModel : public QObject {
  Q_OBJECT

 private slots:
  void passesModelTester() {
    ProjectModel project;
    FieldStatisticsModel model(&project);
    QAbstractItemModelTester tester(&model, QAbstractItemModelTester::FailureReportingMode::QtTest);
    project.setProject(lodestone::testing::demoProject());
    project.setCurrentSiteIndex(1);
    project.setProject(lodestone::Project{});
  }

  void matchesCore() {
    ProjectModel project;
    project.setProject(lodestone::testing::demoProject());
    FieldStatisticsModel model(&project);
    const auto core = lodestone::field_statistics(lodestone::testing::demoProject().sites[0].fingerprints);
    QCOMPARE(model.rowCount(), 7);
    for (int row = 0; row < model.rowCount(); ++row) {
      const auto c = model.component(row);
      const auto& s = core[static_cast<size_t>(c)];
      QCOMPARE(model.index(row, FieldStatisticsModel::StdDev).data(FieldStatisticsModel::RawValueRole).toDouble(),
               s.stddev);
      QCOMPARE(model.index(row, FieldStatisticsModel::Count).data().toInt(), s.n);
    }
    QCOMPARE(model.headerData(0, Qt::Vertical).toString(), QStringLiteral("F"));
    // Indoors the field varies by several uT (Table VII: 4.6-8.1 uT); the demo house is built so.
    const double stdX = model.index(1, FieldStatisticsModel::StdDev).data(FieldStatisticsModel::RawValueRole).toDouble();
    QVERIFY2(stdX > 3.0 && stdX < 9.0, qPrintable(QString::number(stdX)));
  }
};

QTEST_GUILESS_MAIN(TestFieldStatisticsModel)
#include "test_field_statistics_model.moc"
