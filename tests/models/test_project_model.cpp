// ProjectModel: site selection signals, and file errors that leave the open project untouched.
#include <QFile>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QtTest>

#include "demo_fixture.h"
#include "project_model.h"

using lodestone::models::ProjectModel;

class TestProjectModel : public QObject {
  Q_OBJECT

 private slots:
  void setProjectSelectsFirstSite() {
    ProjectModel model;
    QCOMPARE(model.currentSiteIndex(), -1);
    QVERIFY(model.currentSite() == nullptr);
    QSignalSpy about(&model, &ProjectModel::aboutToChangeSite);
    QSignalSpy site(&model, &ProjectModel::siteChanged);
    QSignalSpy project(&model, &ProjectModel::projectChanged);
    const auto& demo = lodestone::testing::demoProject();
    model.setProject(demo);
    QCOMPARE(about.count(), 1);
    QCOMPARE(site.count(), 1);
    QCOMPARE(project.count(), 1);
    QCOMPARE(model.siteNames(), (QStringList{"House", "Street", "House (re-survey)"}));
    QCOMPARE(model.currentSiteIndex(), 0);
    QCOMPARE(model.currentSiteName(), QStringLiteral("House"));
    QCOMPARE(model.fingerprintCount(), static_cast<int>(demo.sites[0].fingerprints.size()));
    QCOMPARE(model.projectName(), QString::fromStdString(demo.name));
  }

  void switchingSites() {
    ProjectModel model;
    model.setProject(lodestone::testing::demoProject());
    QSignalSpy site(&model, &ProjectModel::siteChanged);
    model.setCurrentSiteIndex(1);
    QCOMPARE(site.count(), 1);
    QCOMPARE(model.currentSiteName(), QStringLiteral("Street"));
    QCOMPARE(model.fingerprintCount(),
             static_cast<int>(lodestone::testing::demoProject().sites[1].fingerprints.size()));
    model.setCurrentSiteIndex(1);  // unchanged: no signal
    model.setCurrentSiteIndex(7);  // out of range: ignored
    model.setCurrentSiteIndex(-1);
    QCOMPARE(site.count(), 1);
    QCOMPARE(model.currentSiteIndex(), 1);
  }

  void missingFileKeepsProject() {
    ProjectModel model;
    model.setProject(lodestone::testing::demoProject());
    QSignalSpy project(&model, &ProjectModel::projectChanged);
    QString error;
    QVERIFY(!model.loadFile(QStringLiteral("/nonexistent/dir/house.lodestone"), &error));
    QVERIFY2(!error.isEmpty(), "a failed load must say why");
    QCOMPARE(project.count(), 0);
    QCOMPARE(model.siteCount(), 3);
  }

  void garbageFileIsAnErrorNotACrash() {
    if (!ProjectModel::canReadWriteFiles()) QSKIP("this build has no project-file support (core/io)");
    QTemporaryDir dir;
    const QString path = dir.filePath("garbage.lodestone");
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write("this is not a Lodestone project, just some text\n");
    f.close();
    ProjectModel model;
    model.setProject(lodestone::testing::demoProject());
    QString error;
    QVERIFY(!model.loadFile(path, &error));
    QVERIFY(!error.isEmpty());
    QCOMPARE(model.fingerprintCount(),
             static_cast<int>(lodestone::testing::demoProject().sites[0].fingerprints.size()));
  }

  void saveAndLoadRoundTrip() {
    if (!ProjectModel::canReadWriteFiles()) QSKIP("this build has no project-file support (core/io)");
    QTemporaryDir dir;
    const QString path = dir.filePath("demo.lodestone");
    ProjectModel model;
    model.setProject(lodestone::testing::demoProject());
    QString error;
    QVERIFY2(model.saveFile(path, &error), qPrintable(error));
    QCOMPARE(model.filePath(), path);
    ProjectModel loaded;
    QVERIFY2(loaded.loadFile(path, &error), qPrintable(error));
    QCOMPARE(loaded.siteNames(), model.siteNames());
    QCOMPARE(loaded.fingerprintCount(), model.fingerprintCount());
    QCOMPARE(loaded.filePath(), path);
  }
};

QTEST_GUILESS_MAIN(TestProjectModel)
#include "test_project_model.moc"
