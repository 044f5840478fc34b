// The plan frame and the floors of a project through the model layer, on the demo house with its
// recorded walks: the axis set by a click (PlanEditor::setAxis) and a re-scale keep every
// fingerprint and walk waypoint on its plan pixel, in memory and in the project file, and undo
// brings the old frame back; a re-frame the file refuses half-way changes nothing (one
// transaction); "Add floor" (ProjectModel::addSite) with its name checks, undo and redo, checked
// by reopening the file.
#include <cmath>

#include <QSignalSpy>
#include <QTemporaryDir>
#include <QUndoStack>
#include <QtTest>

#include "demo_fixture.h"
#include "io/project_file.h"
#include "plan_editor.h"
#include "project_model.h"

using lodestone::models::PlanEditor;
using lodestone::models::ProjectModel;

namespace {

QPointF pixelOf(const lodestone::FloorPlan& plan, const lodestone::Point2& p) {
  double u = 0, v = 0;
  plan.to_pixel(p, u, v);
  return {u, v};
}

bool samePixel(const QPointF& a, const QPointF& b) { return std::abs(a.x() - b.x()) < 1e-6 && std::abs(a.y() - b.y()) < 1e-6; }

// The demo without the fingerprints' raw samples (plan edits never touch them); walks are kept,
// since their waypoints must move with the frame.
lodestone::Project demoWithWalks() {
  lodestone::Project p = lodestone::testing::demoProject();
  for (auto& sd : p.sites)
    for (auto& fp : sd.fingerprints) fp.samples.clear();
  return p;
}

// Every fingerprint and waypoint of `after` sits on the plan pixel it had in `before`.
void expectSamePixels(const lodestone::SiteData& before, const lodestone::SiteData& after) {
  QCOMPARE(after.fingerprints.size(), before.fingerprints.size());
  for (size_t k = 0; k < before.fingerprints.size(); ++k)
    QVERIFY(samePixel(pixelOf(before.site.plan, before.fingerprints[k].position),
                      pixelOf(after.site.plan, after.fingerprints[k].position)));
  QCOMPARE(after.walks.size(), before.walks.size());
  for (size_t w = 0; w < before.walks.size(); ++w) {
    QCOMPARE(after.walks[w].waypoints.size(), before.walks[w].waypoints.size());
    for (size_t k = 0; k < before.walks[w].waypoints.size(); ++k)
      QVERIFY(samePixel(pixelOf(before.site.plan, before.walks[w].waypoints[k].position),
                        pixelOf(after.site.plan, after.walks[w].waypoints[k].position)));
  }
}

}  // namespace

class TestPlanFrame : public QObject {
  Q_OBJECT

 private slots:
  void init() {
    dir_ = std::make_unique<QTemporaryDir>();
    project_ = std::make_unique<ProjectModel>();
    project_->setAutosaveFolder(dir_->path());
    project_->setProject(demoWithWalks());
    editor_ = std::make_unique<PlanEditor>(project_.get());
  }
  void cleanup() {
    editor_.reset();
    project_.reset();
    dir_.reset();
  }

  void axisClickTurnsTheFrameAndUndoTurnsItBack() {
    const lodestone::SiteData before = *project_->currentSite();
    QVERIFY(!before.walks.empty() && before.walks[0].waypoints.size() >= 2);
    const lodestone::FloorPlan& plan = before.site.plan;
    QCOMPARE(plan.rotation_deg, 0.0);
    // A click 100 px straight above the origin: the site +x axis now runs up the plan.
    QString error;
    QVERIFY2(editor_->setAxis({plan.origin_u_px, plan.origin_v_px - 100}, &error), qPrintable(error));
    const lodestone::SiteData& turned = *project_->currentSite();
    QCOMPARE(turned.site.plan.rotation_deg, 90.0);
    expectSamePixels(before, turned);
    // Known answer: what was (x, y) is now (y, -x).
    QVERIFY(std::abs(turned.fingerprints[7].position.x - before.fingerprints[7].position.y) < 1e-9);
    QVERIFY(std::abs(turned.fingerprints[7].position.y + before.fingerprints[7].position.x) < 1e-9);
    QVERIFY(project_->undoStack()->undoText().contains(QStringLiteral("axis")));
    {
      const lodestone::Project onDisk = lodestone::ProjectFile::open(project_->filePath().toStdString()).load();
      QCOMPARE(onDisk.sites[0].site.plan.rotation_deg, 90.0);
      expectSamePixels(before, onDisk.sites[0]);
      QCOMPARE(onDisk.sites[0].walks[0].waypoints[1].position.x, turned.walks[0].waypoints[1].position.x);
    }

    project_->undoStack()->undo();
    const lodestone::SiteData& back = *project_->currentSite();
    QCOMPARE(back.site.plan.rotation_deg, 0.0);
    for (size_t k = 0; k < before.fingerprints.size(); ++k)
      QVERIFY(std::abs(back.fingerprints[k].position.x - before.fingerprints[k].position.x) < 1e-9);
    QVERIFY(std::abs(back.walks[0].waypoints[1].position.y - before.walks[0].waypoints[1].position.y) < 1e-9);
    QCOMPARE(lodestone::ProjectFile::open(project_->filePath().toStdString()).load().sites[0].site.plan.rotation_deg, 0.0);
    project_->undoStack()->redo();
    QCOMPARE(project_->currentSite()->site.plan.rotation_deg, 90.0);

    // The origin itself gives no direction: refused, nothing on the stack.
    const int steps = project_->undoStack()->count();
    QVERIFY(!editor_->setAxis({plan.origin_u_px, plan.origin_v_px}, &error));
    QVERIFY(error.contains(QStringLiteral("away from the origin")));
    QCOMPARE(project_->undoStack()->count(), steps);
  }

  void rescaleMovesWalkWaypointsToo() {
    const lodestone::SiteData before = *project_->currentSite();
    QSignalSpy walks(project_.get(), &ProjectModel::walksChanged);
    QString error;
    QVERIFY(editor_->setScale({100, 700}, {600, 700}, 12.5, &error));  // 0.025 m/px
    QCOMPARE(walks.count(), 1);
    const lodestone::SiteData& after = *project_->currentSite();
    QCOMPARE(after.site.plan.metres_per_pixel, 0.025);
    expectSamePixels(before, after);
    const lodestone::Point2 w0 = before.walks[0].waypoints[1].position;
    QVERIFY(std::abs(after.walks[0].waypoints[1].position.x - w0.x * 1.25) < 1e-9);
    {
      const lodestone::Project onDisk = lodestone::ProjectFile::open(project_->filePath().toStdString()).load();
      expectSamePixels(before, onDisk.sites[0]);
      QCOMPARE(onDisk.sites[0].walks[0].samples.size(), before.walks[0].samples.size());
    }
    project_->undoStack()->undo();
    QVERIFY(std::abs(project_->currentSite()->walks[0].waypoints[1].position.x - w0.x) < 1e-9);
    const lodestone::Project onDisk = lodestone::ProjectFile::open(project_->filePath().toStdString()).load();
    QCOMPARE(onDisk.sites[0].site.plan.metres_per_pixel, 0.02);
    QVERIFY(std::abs(onDisk.sites[0].walks[0].waypoints[1].position.x - w0.x) < 1e-9);
  }

  void aReframeTheFileRefusesChangesNothing() {
    QVERIFY(editor_->setGrid(1.0, {0.125, 0.0}));  // the first edit writes the autosave file
    const lodestone::SiteData before = *project_->currentSite();
    // Another handle (same process, so the lock is shared) deletes the last walk behind the model's
    // back: the re-frame then fails at that walk, after the site row and every fingerprint.
    {
      lodestone::ProjectFile other = lodestone::ProjectFile::open(project_->filePath().toStdString());
      other.delete_walk(before.walks.back().id);
    }
    QSignalSpy failed(project_.get(), &ProjectModel::editFailed);
    const int steps = project_->undoStack()->count();
    QString error;
    QVERIFY(!editor_->setScale({100, 700}, {600, 700}, 12.5, &error));
    QCOMPARE(failed.count(), 1);
    QVERIFY(failed.at(0).at(0).toString().contains(QStringLiteral("old one is kept")));
    QCOMPARE(project_->undoStack()->count(), steps);
    QCOMPARE(project_->currentSite()->site.plan.metres_per_pixel, 0.02);  // memory unchanged
    const lodestone::Project onDisk = lodestone::ProjectFile::open(project_->filePath().toStdString()).load();
    QCOMPARE(onDisk.sites[0].site.plan.metres_per_pixel, 0.02);             // and the file too
    for (size_t k = 0; k < before.fingerprints.size(); ++k)
      QCOMPARE(onDisk.sites[0].fingerprints[k].position.x, before.fingerprints[k].position.x);
    QCOMPARE(onDisk.sites[0].walks[0].waypoints[1].position.x, before.walks[0].waypoints[1].position.x);
  }

  void addFloorUndoRedoAndTheFile() {
    QSignalSpy projectChanged(project_.get(), &ProjectModel::projectChanged);
    QString error;
    QVERIFY2(project_->addSite(QStringLiteral("  First floor "), &error), qPrintable(error));
    QCOMPARE(project_->siteNames(), (QStringList{"House", "Street", "House (re-survey)", "First floor"}));
    QCOMPARE(project_->currentSiteIndex(), 3);
    QVERIFY(project_->currentSite()->fingerprints.empty());
    QVERIFY(projectChanged.count() >= 1);
    QCOMPARE(project_->undoStack()->undoText(), QStringLiteral("Add floor First floor"));
    const auto reopen = [this] { return lodestone::ProjectFile::open(project_->filePath().toStdString()).load(); };
    QCOMPARE(reopen().sites.size(), size_t(4));
    QCOMPARE(reopen().sites[3].site.name, std::string("First floor"));
    QCOMPARE(reopen().sites[0].fingerprints.size(), project_->site(0)->fingerprints.size());

    // Empty and taken names are refused with a reason, and nothing joins the undo stack.
    const int steps = project_->undoStack()->count();
    QVERIFY(!project_->addSite(QStringLiteral("   "), &error));
    QVERIFY(error.contains(QStringLiteral("needs a name")));
    QVERIFY(!project_->addSite(QStringLiteral("House"), &error));
    QVERIFY(error.contains(QStringLiteral("already a floor called")));
    QCOMPARE(project_->undoStack()->count(), steps);
    QCOMPARE(project_->siteCount(), 4);

    // A plan edit on the new floor, then undo both: the floor is gone from memory and file.
    QVERIFY(editor_->setGrid(0.5, {0, 0}));
    project_->undoStack()->undo();
    project_->undoStack()->undo();
    QCOMPARE(project_->siteNames(), (QStringList{"House", "Street", "House (re-survey)"}));
    QCOMPARE(project_->currentSiteIndex(), 0);  // back where the surveyor was
    QCOMPARE(reopen().sites.size(), size_t(3));
    // Redo: the same floor, and its grid edit, come back.
    project_->undoStack()->redo();
    QCOMPARE(project_->siteCount(), 4);
    QCOMPARE(project_->currentSiteIndex(), 3);
    QCOMPARE(project_->currentSite()->site.grid_cell_m, 1.0);
    project_->undoStack()->redo();
    QCOMPARE(project_->currentSite()->site.grid_cell_m, 0.5);
    const lodestone::Project onDisk = reopen();
    QCOMPARE(onDisk.sites.size(), size_t(4));
    QCOMPARE(onDisk.sites[3].site.name, std::string("First floor"));
    QCOMPARE(onDisk.sites[3].site.grid_cell_m, 0.5);
  }

  void firstFloorOfAnEmptyProject() {
    project_->setProject(lodestone::Project{});
    QCOMPARE(project_->currentSiteIndex(), -1);
    QString error;
    QVERIFY2(project_->addSite(QStringLiteral("Ground floor"), &error), qPrintable(error));
    QCOMPARE(project_->currentSiteIndex(), 0);
    QCOMPARE(project_->currentSiteName(), QStringLiteral("Ground floor"));
    project_->undoStack()->undo();
    QCOMPARE(project_->siteCount(), 0);
    QCOMPARE(project_->currentSiteIndex(), -1);
  }

 private:
  std::unique_ptr<QTemporaryDir> dir_;
  std::unique_ptr<ProjectModel> project_;
  std::unique_ptr<PlanEditor> editor_;
};

QTEST_GUILESS_MAIN(TestPlanFrame)
#include "test_plan_frame.moc"
