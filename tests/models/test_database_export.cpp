// File > Export database... below the widgets: every format through models::exportSiteDatabase
// (the core code of `lodestone-cli export`), GeoJSON refused for a site without a geo-reference
// and accepted once PlanEditor::setGeoReference gives one (undoable, written to the project file),
// out-of-range geo-references refused, and the proposed file names and folders.
#include <QFile>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QUndoStack>
#include <QtTest>

#include "database_export.h"
#include "demo_fixture.h"
#include "io/project_file.h"
#include "plan_editor.h"
#include "project_model.h"

using lodestone::models::PlanEditor;
using lodestone::models::ProjectModel;

namespace {

lodestone::Project lightDemo() {
  lodestone::Project p = lodestone::testing::demoProject();
  for (auto& sd : p.sites) {
    for (auto& fp : sd.fingerprints) fp.samples.clear();
    sd.walks.clear();
  }
  return p;
}

QByteArray head(const QString& path, int n) {
  QFile f(path);
  if (!f.open(QIODevice::ReadOnly)) return {};
  return f.read(n);
}

int siteIndex(const ProjectModel& project, const char* name) {
  const auto& sites = project.project().sites;
  for (std::size_t i = 0; i < sites.size(); ++i)
    if (sites[i].site.name == name) return static_cast<int>(i);
  return -1;
}

}  // namespace

class TestDatabaseExport : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() { QStandardPaths::setTestModeEnabled(true); }  // QSettings away from the user's
  void init() {
    dir_ = std::make_unique<QTemporaryDir>();
    project_ = std::make_unique<ProjectModel>();
    project_->setAutosaveFolder(dir_->path());
    project_->setProject(lightDemo());
  }
  void cleanup() {
    project_.reset();
    dir_.reset();
  }

  void everyFormatOfAGeoReferencedSite() {
    const int house = siteIndex(*project_, "House");
    QVERIFY(house >= 0);
    QVERIFY(project_->project().sites[static_cast<std::size_t>(house)].site.geo.has_value());
    for (const char* ext : {"csv", "json", "geojson", "gpkg"}) {
      const QString path = dir_->filePath(QStringLiteral("house.") + QLatin1String(ext));
      QString message, error;
      QVERIFY2(lodestone::models::exportSiteDatabase(*project_, house, path, QString(), &message, &error),
               qPrintable(error));
      QVERIFY2(message.contains(QStringLiteral("217 fingerprints of House")), qPrintable(message));
      QVERIFY2(message.contains(QStringLiteral("house.") + QLatin1String(ext)), qPrintable(message));
      QVERIFY(QFile::exists(path));
    }
    QCOMPARE(head(dir_->filePath(QStringLiteral("house.csv")), 5), QByteArray("site,"));
    QVERIFY(head(dir_->filePath(QStringLiteral("house.geojson")), 200).contains("FeatureCollection"));
    // A GeoPackage is an SQLite file whose application id (bytes 68-71) reads "GPKG".
    const QByteArray gpkg = head(dir_->filePath(QStringLiteral("house.gpkg")), 72);
    QCOMPARE(gpkg.left(15), QByteArray("SQLite format 3"));
    QCOMPARE(gpkg.mid(68, 4), QByteArray("GPKG"));
  }

  void theFilterGivesTheFormatOfAPathWithoutExtension() {
    QString message, error, written;
    const QString filter = QStringLiteral("GeoPackage (*.gpkg)");
    QVERIFY2(lodestone::models::exportSiteDatabase(*project_, 0, dir_->filePath(QStringLiteral("plain")), filter,
                                                   &message, &error, &written),
             qPrintable(error));
    QCOMPARE(written, dir_->filePath(QStringLiteral("plain.gpkg")));
    QVERIFY(QFile::exists(written));
    QVERIFY(!lodestone::models::exportSiteDatabase(*project_, 0, dir_->filePath(QStringLiteral("x.xml")), filter,
                                                   &message, &error));
    QVERIFY2(error.contains(QStringLiteral(".gpkg")), qPrintable(error));
    QVERIFY(!lodestone::models::exportSiteDatabase(*project_, 0, dir_->filePath(QStringLiteral("no/such/x.csv")),
                                                   filter, &message, &error));
    QVERIFY(!error.isEmpty());
    QVERIFY(!lodestone::models::exportSiteDatabase(*project_, 99, dir_->filePath(QStringLiteral("y.csv")), filter,
                                                   &message, &error));
  }

  void geoJsonNeedsTheGeoReferenceTheFloorPlanPageSets() {
    const int street = siteIndex(*project_, "Street");
    QVERIFY(street >= 0);
    project_->setCurrentSiteIndex(street);
    QVERIFY(!project_->currentSite()->site.geo);
    const QString path = dir_->filePath(QStringLiteral("street.geojson"));
    QString message, error;
    QVERIFY(!lodestone::models::exportSiteDatabase(*project_, street, path, QString(), &message, &error));
    QVERIFY2(error.contains(QStringLiteral("Geo-reference")) && error.contains(QStringLiteral("GeoPackage")),
             qPrintable(error));
    QVERIFY(!QFile::exists(path));

    PlanEditor editor(project_.get());
    QVERIFY(!editor.setGeoReference(lodestone::GeoReference{95.0, 4.0, 0.0}, &error));
    QVERIFY2(error.contains(QStringLiteral("latitude")), qPrintable(error));
    QVERIFY(!editor.setGeoReference(lodestone::GeoReference{51.0, 200.0, 0.0}, &error));
    QVERIFY(!editor.setGeoReference(lodestone::GeoReference{51.0, 4.0, std::nan("")}, &error));
    const int steps = project_->undoStack()->count();
    QVERIFY2(editor.setGeoReference(lodestone::GeoReference{51.2194, 4.4025, -30.0}, &error), qPrintable(error));
    QCOMPARE(project_->undoStack()->count(), steps + 1);
    QCOMPARE(project_->currentSite()->site.geo->rotation_deg, 330.0);  // bearings kept in 0..360
    QVERIFY2(lodestone::models::exportSiteDatabase(*project_, street, path, QString(), &message, &error),
             qPrintable(error));
    QVERIFY(message.contains(QStringLiteral("75 fingerprints of Street")));
    // In the project file too (a reopened project exports the same).
    const lodestone::Project onDisk = lodestone::load_project(project_->filePath().toStdString());
    QVERIFY(onDisk.find_site("Street")->site.geo.has_value());
    QCOMPARE(onDisk.find_site("Street")->site.geo->origin_lat_deg, 51.2194);

    project_->undoStack()->undo();
    QVERIFY(!project_->currentSite()->site.geo);
    QVERIFY(!lodestone::models::exportSiteDatabase(*project_, street, path, QString(), &message, &error));
    project_->undoStack()->redo();
    QVERIFY(editor.setGeoReference(std::nullopt, &error));  // removed, as one more step
    QVERIFY(!project_->currentSite()->site.geo);
  }

  void proposedNamesAreTheSiteInTheLastFolder() {
    const QString p = lodestone::models::proposedExportPath(QStringLiteral("Floor 2/East"), QStringLiteral("JSON (*.json)"));
    QVERIFY2(p.endsWith(QStringLiteral("Floor 2_East.json")), qPrintable(p));
    lodestone::models::rememberSaveFolder(dir_->filePath(QStringLiteral("any.lodestone")));
    QCOMPARE(lodestone::models::proposedSaveFolder(), dir_->path());
  }

 private:
  std::unique_ptr<QTemporaryDir> dir_;
  std::unique_ptr<ProjectModel> project_;
};

QTEST_GUILESS_MAIN(TestDatabaseExport)
#include "test_database_export.moc"
