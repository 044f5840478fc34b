// PlanEditor and its undo commands on the demo house: rooms, obstacles, grid, plan import (PNG,
// garbage, PDF when built in), scale and origin that keep every fingerprint on its plan pixel,
// undo/redo restoring the core exactly, edits reaching the project file; SiteStatisticsModel
// (QAbstractItemModelTester) against the core; the difference map between two surveys.
#include <cmath>

#include <QAbstractItemModelTester>
#include <QImage>
#include <QPainter>
#include <QTemporaryDir>
#include <QUndoStack>
#include <QtTest>

#if __has_include(<QPdfWriter>)
#include <QPdfWriter>
#endif

#include "component_names.h"
#include "demo_fixture.h"
#include "fingerprint/field_statistics.h"
#include "heatmap_model.h"
#include "io/project_file.h"
#include "plan_editor.h"
#include "project_model.h"
#include "site_statistics_model.h"
#include "survey/site_summary.h"

using lodestone::models::PlanEditor;
using lodestone::models::ProjectModel;

namespace {

QPointF pixelOf(const lodestone::FloorPlan& plan, const lodestone::Point2& p) {
  double u = 0, v = 0;
  plan.to_pixel(p, u, v);
  return {u, v};
}

// The demo without raw samples and walks: plan edits never touch them, and every edit here is written
// to the project file, which stays small and fast this way.
lodestone::Project lightDemo() {
  lodestone::Project p = lodestone::testing::demoProject();
  for (auto& sd : p.sites) {
    for (auto& fp : sd.fingerprints) fp.samples.clear();
    sd.walks.clear();
  }
  return p;
}

}  // namespace

class TestPlanEditor : public QObject {
  Q_OBJECT

 private slots:
  void init() {
    dir_ = std::make_unique<QTemporaryDir>();
    project_ = std::make_unique<ProjectModel>();
    project_->setAutosaveFolder(dir_->path());
    project_->setProject(lightDemo());
    editor_ = std::make_unique<PlanEditor>(project_.get());
  }
  void cleanup() {
    editor_.reset();
    project_.reset();
    dir_.reset();
  }

  void roomsAndObstaclesUndoRedoAndReachTheFile() {
    const auto rooms0 = project_->currentSite()->site.rooms.size();
    QString error;
    QVERIFY(editor_->addRoom(QStringLiteral("Pantry"), QPolygonF({{1, 1}, {3, 1}, {3, 2}, {1, 2}}), &error));
    QCOMPARE(project_->currentSite()->site.rooms.size(), rooms0 + 1);
    QCOMPARE(project_->currentSite()->site.rooms.back().name, std::string("Pantry"));
    // A duplicate name and a degenerate outline are refused without an undo entry.
    const int steps = project_->undoStack()->count();
    QVERIFY(!editor_->addRoom(QStringLiteral("Pantry"), QPolygonF({{5, 5}, {6, 5}, {6, 6}}), &error));
    QVERIFY(error.contains(QStringLiteral("already")));
    QVERIFY(!editor_->addRoom(QString(), QPolygonF({{5, 5}, {6, 5}}), &error));
    QCOMPARE(project_->undoStack()->count(), steps);

    const auto obstacles0 = project_->currentSite()->site.obstacles.size();
    QVERIFY(editor_->addObstacle(QPolygonF(QRectF(4, 4, 1, 0.6)), &error));
    QCOMPARE(project_->currentSite()->site.obstacles.size(), obstacles0 + 1);
    QCOMPARE(project_->currentSite()->site.obstacles.back().size(), size_t(4));  // closing point dropped

    // The edits are in the autosave file already.
    const lodestone::Project onDisk = lodestone::ProjectFile::open(project_->filePath().toStdString()).load();
    QCOMPARE(onDisk.sites[0].site.rooms.size(), rooms0 + 1);
    QCOMPARE(onDisk.sites[0].site.obstacles.size(), obstacles0 + 1);

    project_->undoStack()->undo();
    QCOMPARE(project_->currentSite()->site.obstacles.size(), obstacles0);
    project_->undoStack()->undo();
    QCOMPARE(project_->currentSite()->site.rooms.size(), rooms0);
    project_->undoStack()->redo();
    QCOMPARE(project_->currentSite()->site.rooms.back().name, std::string("Pantry"));
    QVERIFY(editor_->removeRoom(static_cast<int>(rooms0)));
    QCOMPARE(project_->currentSite()->site.rooms.size(), rooms0);
  }

  void gridIsValidated() {
    QString error;
    QVERIFY(editor_->setGrid(0.5, {0.25, 0.0}, &error));
    QCOMPARE(project_->currentSite()->site.grid_cell_m, 0.5);
    QCOMPARE(project_->currentSite()->site.grid_origin.x, 0.25);
    const int steps = project_->undoStack()->count();
    QVERIFY(!editor_->setGrid(0.0, {0, 0}, &error));
    QVERIFY(!error.isEmpty());
    QCOMPARE(project_->undoStack()->count(), steps);
    project_->undoStack()->undo();
    QCOMPARE(project_->currentSite()->site.grid_cell_m, 1.0);
  }

  void rescaleKeepsFingerprintsOnTheirPlanPixels() {
    const lodestone::SiteData before = *project_->currentSite();
    QCOMPARE(before.site.plan.metres_per_pixel, 0.02);
    const QPointF px0 = pixelOf(before.site.plan, before.fingerprints[10].position);
    // 500 px measured as 12.5 m: 0.025 m/px.
    QString error;
    QVERIFY(editor_->setScale({100, 700}, {600, 700}, 12.5, &error));
    const lodestone::SiteData& after = *project_->currentSite();
    QCOMPARE(after.site.plan.metres_per_pixel, 0.025);
    const QPointF px1 = pixelOf(after.site.plan, after.fingerprints[10].position);
    QVERIFY(std::abs(px1.x() - px0.x()) < 1e-9 && std::abs(px1.y() - px0.y()) < 1e-9);
    QCOMPARE(after.fingerprints[10].position.x, before.fingerprints[10].position.x * 1.25);
    QCOMPARE(after.site.rooms[0].outline[2].x, before.site.rooms[0].outline[2].x * 1.25);
    // In the file too.
    const lodestone::Project onDisk = lodestone::ProjectFile::open(project_->filePath().toStdString()).load();
    QCOMPARE(onDisk.sites[0].site.plan.metres_per_pixel, 0.025);
    QCOMPARE(onDisk.sites[0].fingerprints[10].position.x, after.fingerprints[10].position.x);

    project_->undoStack()->undo();
    const lodestone::SiteData& undone = *project_->currentSite();
    QCOMPARE(undone.site.plan.metres_per_pixel, 0.02);
    QVERIFY(std::abs(undone.fingerprints[10].position.x - before.fingerprints[10].position.x) < 1e-9);
    QVERIFY(std::abs(undone.site.rooms[0].outline[2].y - before.site.rooms[0].outline[2].y) < 1e-9);

    // A zero distance and coincident points are refused.
    QVERIFY(!editor_->setScale({100, 700}, {600, 700}, 0.0, &error));
    QVERIFY(!editor_->setScale({100, 700}, {100.2, 700}, 3.0, &error));
    QVERIFY(error.contains(QStringLiteral("pixel")));
    const lodestone::ScaleCheck shortRef = editor_->checkScale({0, 0}, {40, 0}, 0.8);
    QVERIFY(shortRef.shorter_than_5m && shortRef.shorter_than_10pct);  // 40 px of a 700 px plan
  }

  void originMovesTheFrame() {
    const lodestone::SiteData before = *project_->currentSite();
    const QPointF px = pixelOf(before.site.plan, before.fingerprints[0].position);
    QVERIFY(editor_->setOrigin(px));
    QVERIFY(std::abs(project_->currentSite()->fingerprints[0].position.x) < 1e-9);
    QVERIFY(std::abs(project_->currentSite()->fingerprints[0].position.y) < 1e-9);
    project_->undoStack()->undo();
    QVERIFY(std::abs(project_->currentSite()->fingerprints[0].position.x - before.fingerprints[0].position.x) < 1e-9);
  }

  void importPngJpegAndRejectGarbage() {
    // A fresh, empty floor: the plan starts unscaled with the origin at its bottom-left corner.
    lodestone::Project p;
    p.name = "Flat";
    p.sites.push_back({});
    p.sites[0].site.name = "Second floor";
    project_->setProject(p);
    QImage img(640, 480, QImage::Format_RGB32);
    img.fill(Qt::white);
    const QString png = dir_->filePath(QStringLiteral("plan.png")), jpg = dir_->filePath(QStringLiteral("plan.jpg"));
    QVERIFY(img.save(png));
    QVERIFY(img.save(jpg));
    QString error;
    QVERIFY2(editor_->importPlan(png, &error), qPrintable(error));
    const lodestone::FloorPlan& plan = project_->currentSite()->site.plan;
    QCOMPARE(plan.width_px, 640);
    QCOMPARE(plan.height_px, 480);
    QVERIFY(!plan.scaled());
    QCOMPARE(plan.origin_v_px, 480.0);
    QVERIFY(!QImage::fromData(plan.image.data(), static_cast<int>(plan.image.size())).isNull());
    QVERIFY2(editor_->importPlan(jpg, &error), qPrintable(error));

    const QString junk = dir_->filePath(QStringLiteral("junk.png"));
    QFile f(junk);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write("not an image at all");
    f.close();
    const int steps = project_->undoStack()->count();
    QVERIFY(!editor_->importPlan(junk, &error));
    QVERIFY(error.contains(QStringLiteral("not a PNG or JPEG")));
    QVERIFY(!editor_->importPlan(dir_->filePath(QStringLiteral("missing.png")), &error));
    QCOMPARE(project_->undoStack()->count(), steps);
    project_->undoStack()->undo();  // back to the PNG
    QCOMPARE(project_->currentSite()->site.plan.image_path, png.toStdString());
  }

  void importPdfPageOrSayWhyNot() {
    const QString pdf = dir_->filePath(QStringLiteral("plan.pdf"));
    QString error;
#if __has_include(<QPdfWriter>)
    {
      QPdfWriter writer(pdf);
      writer.setPageSize(QPageSize(QPageSize::A4));
      QPainter painter(&writer);
      painter.drawRect(QRect(100, 100, 2000, 1500));
    }
#endif
    if (!PlanEditor::pdfSupported()) {
      QVERIFY(!editor_->importPlan(pdf, &error));
      QVERIFY(error.contains(QStringLiteral("qt6-pdf-dev")));
      return;
    }
    QVERIFY2(editor_->importPlan(pdf, &error, 0, 100.0), qPrintable(error));
    const lodestone::FloorPlan& plan = project_->currentSite()->site.plan;
    QVERIFY(std::abs(plan.width_px - 827) <= 2);  // A4 is 8.27 in wide
    QVERIFY(!editor_->importPlan(pdf, &error, 5));
    QVERIFY(error.contains(QStringLiteral("does not exist")));
  }

  void siteStatisticsFollowTheCore() {
    lodestone::models::SiteStatisticsModel model(project_.get());
    QAbstractItemModelTester tester(&model, QAbstractItemModelTester::FailureReportingMode::QtTest);
    const auto& sites = project_->project().sites;
    QCOMPARE(model.columnCount(), static_cast<int>(sites.size()));
    QCOMPARE(model.headerData(0, Qt::Horizontal).toString(), QString::fromStdString(sites[0].site.name));
    const auto stats = lodestone::field_statistics(sites[1].fingerprints);
    const int xsRow = static_cast<int>(lodestone::models::displayComponents().indexOf(lodestone::Component::Xs));
    QCOMPARE(model.index(xsRow, 1).data(lodestone::models::SiteStatisticsModel::RawValueRole).toDouble(),
             stats[static_cast<int>(lodestone::Component::Xs)].stddev);
    const auto summary = lodestone::summarize_site(sites[0]);
    using SM = lodestone::models::SiteStatisticsModel;
    QCOMPARE(model.index(model.summaryRow(SM::SurveyedCells), 0).data().toInt(), summary.surveyed_cells);
    QCOMPARE(model.index(model.summaryRow(SM::RoomArea), 0).data(SM::RawValueRole).toDouble(), summary.room_area_m2);
    // An edit of the site shows up.
    QVERIFY(editor_->addRoom(QStringLiteral("Shed"), QPolygonF({{20, 0}, {22, 0}, {22, 2}, {20, 2}})));
    QCOMPARE(model.index(model.summaryRow(SM::RoomArea), 0).data(SM::RawValueRole).toDouble(), summary.room_area_m2 + 4.0);
  }

  void differenceMapHighlightsTheMovedSpeaker() {
    lodestone::Project p = lightDemo();
    lodestone::SiteData moved = p.sites[0];
    moved.site.name = "House (speaker moved)";
    // The speaker now sits at (4, 4): the four cells around it change by about 7 uT, the rest by noise.
    int changedCells = 0;
    for (auto& fp : moved.fingerprints) {
      const double d = std::hypot(fp.position.x - 4.0, fp.position.y - 4.0);
      double& f = fp.mean[static_cast<int>(lodestone::Component::F)];
      if (d < 1.0) {
        f += 9.0 - 3.0 * d;
        ++changedCells;
      } else {
        f += 0.3;
      }
    }
    QCOMPARE(changedCells, 4);
    p.sites.push_back(moved);
    project_->setProject(p);
    project_->setCurrentSiteIndex(static_cast<int>(p.sites.size()) - 1);
    lodestone::models::HeatmapModel heatmap(project_.get());
    heatmap.setCompareSite(0);
    QVERIFY(heatmap.isDifference());
    QVERIFY(heatmap.hasData());
    QCOMPARE(heatmap.changedCells().size(), changedCells);
    QCOMPARE(heatmap.comparedCellCount(), static_cast<int>(moved.fingerprints.size()));
    QVERIFY(heatmap.rangeMin() < 0 && heatmap.rangeMax() == -heatmap.rangeMin());
    QVERIFY(heatmap.title().startsWith(QStringLiteral("\u0394")));
    heatmap.setChangeThreshold(10.0);
    QCOMPARE(heatmap.changedCells().size(), 0);
    heatmap.setCompareSite(-1);
    QVERIFY(!heatmap.isDifference());
    QVERIFY(heatmap.changedCells().isEmpty());
  }

 private:
  std::unique_ptr<QTemporaryDir> dir_;
  std::unique_ptr<ProjectModel> project_;
  std::unique_ptr<PlanEditor> editor_;
};

QTEST_MAIN(TestPlanEditor)
#include "test_plan_editor.moc"
