// SurveyModel, CaptureSession, SurveyWalkModel and the undo commands over ProjectModel, driven by
// the simulator through SourceManager (ticked by hand, so every run is the same): captures land in
// the project file as they complete, undo/redo change file and memory together, a disconnect
// abandons a capture without storing anything and the capture resumes when the sensor is back.
#include <QAbstractItemModelTester>
#include <QFile>
#include <QProcess>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>
#include <QUndoStack>

#include <sqlite3.h>

#include "capture_session.h"
#include "project_model.h"
#include "sim/demo_site.h"
#include "survey/plan_scale.h"
#include "simulated_source.h"
#include "source_manager.h"
#include "survey_model.h"
#include "survey_walk_model.h"

using namespace lodestone;
using models::ProjectModel;
using models::SurveyModel;
using State = models::SurveyModel::CellState;

namespace {

// The demo project built cheaply (its fingerprints are dropped anyway): same sites, rooms, grid.
const Project& cheapDemo() {
  static const Project p = [] {
    DemoOptions o;
    o.samples_per_cell = 1;
    o.keep_raw_samples = false;
    o.walk_count = 0;
    return make_demo_project(o);
  }();
  return p;
}

// The demo house with its survey not done yet.
Project emptyHouse() {
  Project p = cheapDemo();
  p.sites.resize(1);
  p.sites[0].fingerprints.clear();
  p.sites[0].walks.clear();
  return p;
}

qint64 rowsIn(const QString& file, const char* sql) {
  sqlite3* db = nullptr;
  sqlite3_stmt* st = nullptr;
  qint64 n = -1;
  if (sqlite3_open_v2(file.toUtf8().constData(), &db, SQLITE_OPEN_READONLY, nullptr) == SQLITE_OK &&
      sqlite3_prepare_v2(db, sql, -1, &st, nullptr) == SQLITE_OK && sqlite3_step(st) == SQLITE_ROW)
    n = sqlite3_column_int64(st, 0);
  sqlite3_finalize(st);
  sqlite3_close(db);
  return n;
}

struct Rig {
  QTemporaryDir dir;
  ProjectModel project;
  models::SourceManager sources;
  sensors::SimulatedSource* sim = nullptr;
  SurveyModel* survey = nullptr;
  Rig() {
    project.setAutosaveFolder(dir.path());
    project.setProject(emptyHouse());
    auto s = std::make_unique<sensors::SimulatedSource>();
    sim = s.get();
    sources.setSource(std::move(s));
    sources.start();
    survey = new SurveyModel(&project, &sources, &project);
    survey->setSamplesPerCapture(20);
  }
  void ticks(int n) {
    for (int i = 0; i < n; ++i) sim->tick();
  }
  qint64 storedFingerprints() const { return rowsIn(project.filePath(), "SELECT COUNT(*) FROM fingerprints"); }
};

}  // namespace

class TestSurveyModel : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

  void cellsAndModelContract() {
    Rig rig;
    QAbstractItemModelTester tester(rig.survey, QAbstractItemModelTester::FailureReportingMode::QtTest);
    QVERIFY(rig.survey->rowCount() > 50);
    QCOMPARE(rig.survey->progress().done, 0);
    QCOMPARE(rig.survey->progress().total, rig.survey->rowCount());
    // A click snaps to the centre of its cell.
    const int row = rig.survey->rowAt({3.3, 2.8});
    QVERIFY(row >= 0);
    QCOMPARE(rig.survey->centreOf(row), QPointF(3.5, 2.5));
    QCOMPARE(rig.survey->stateOf(row), State::Empty);
    // Obstacles (a cabinet at x 11..14, y 8..9) are not cells.
    QCOMPARE(rig.survey->rowAt({12.5, 8.5}), -1);
    QString why;
    QVERIFY(!rig.survey->clickAt({12.5, 8.5}, &why));
    QVERIFY(why.contains(QStringLiteral("outside the survey area")));
    // Switching sites resets the model (the tester checks the signals).
    rig.project.setProject(cheapDemo());
    rig.project.setCurrentSiteIndex(1);
    QVERIFY(rig.survey->rowCount() > 0);
  }

  void captureUndoRedoGoToTheFile() {
    Rig rig;
    QAbstractItemModelTester tester(rig.survey, QAbstractItemModelTester::FailureReportingMode::QtTest);
    QSignalSpy finished(rig.survey, &SurveyModel::captureFinished);
    QVERIFY(rig.survey->clickAt({3.3, 2.8}));
    const int row = rig.survey->capturingRow();
    QCOMPARE(rig.survey->stateOf(row), State::Capturing);
    QCOMPARE(rig.sim->position().x, 3.5);  // the simulated surveyor went to the cell
    rig.ticks(19);
    QCOMPARE(finished.count(), 0);
    rig.ticks(1);
    QCOMPARE(finished.count(), 1);
    QCOMPARE(rig.survey->stateOf(row), State::Done);
    QVERIFY(rig.project.hasOpenFile());
    QVERIFY(rig.project.isAutosave());
    QVERIFY(rig.project.filePath().startsWith(rig.dir.path()));
    QCOMPARE(rig.storedFingerprints(), 1);
    QCOMPARE(rowsIn(rig.project.filePath(), "SELECT sample_count FROM fingerprint_samples"), 20);
    const Fingerprint& fp = rig.project.currentSite()->fingerprints.back();
    QCOMPARE(fp.sample_count, 20);
    QCOMPARE(fp.samples.size(), size_t(20));
    QCOMPARE(QString::fromStdString(fp.sensor_id), rig.sources.sourceId());
    QVERIFY(fp.timestamp > 1.6e9);
    QCOMPARE(fp.position.x, 3.5);
    // The demo field at that point (the simulator's noise is 0.5 uT).
    const DemoField field(1);
    QVERIFY(std::abs(value(fp.mean, Component::F) - field.field_at({3.5, 2.5}).norm()) < 1.0);
    QCOMPARE(rig.survey->progress().done, 1);

    rig.project.undoStack()->undo();
    QCOMPARE(rig.survey->stateOf(row), State::Empty);
    QCOMPARE(rig.storedFingerprints(), 0);
    QCOMPARE(rig.survey->progress().done, 0);
    rig.project.undoStack()->redo();
    QCOMPARE(rig.survey->stateOf(row), State::Done);
    QCOMPARE(rig.storedFingerprints(), 1);

    // Note, delete and re-capture, each undoable.
    QVERIFY(rig.survey->setNote(row, QStringLiteral("by the radiator")));
    QCOMPARE(rowsIn(rig.project.filePath(), "SELECT COUNT(*) FROM fingerprints WHERE note = 'by the radiator'"), 1);
    rig.project.undoStack()->undo();
    QCOMPARE(rowsIn(rig.project.filePath(), "SELECT COUNT(*) FROM fingerprints WHERE note = 'by the radiator'"), 0);
    rig.project.undoStack()->redo();
    QVERIFY(rig.survey->capture(row));
    rig.ticks(20);
    QCOMPARE(rig.storedFingerprints(), 1);  // replaced in place, note kept
    QCOMPARE(QString::fromStdString(rig.project.currentSite()->fingerprints.back().note), QStringLiteral("by the radiator"));
    QVERIFY(rig.survey->deleteCell(row));
    QCOMPARE(rig.storedFingerprints(), 0);
    QCOMPARE(rig.survey->stateOf(row), State::Empty);
    rig.project.undoStack()->undo();
    QCOMPARE(rig.storedFingerprints(), 1);
    QCOMPARE(rig.survey->stateOf(row), State::Done);
  }

  void unstableCaptureIsWarned() {
    Rig rig;
    rig.survey->setStabilityThreshold(0.05);  // below the simulator's 0.5 uT noise
    QSignalSpy finished(rig.survey, &SurveyModel::captureFinished);
    QVERIFY(rig.survey->clickAt({1.5, 1.5}));
    const int row = rig.survey->capturingRow();
    rig.ticks(20);
    QCOMPARE(finished.count(), 1);
    QCOMPARE(finished.at(0).at(1).toBool(), false);
    QVERIFY(finished.at(0).at(2).toString().contains(QStringLiteral("re-capture")));
    QCOMPARE(rig.survey->stateOf(row), State::Warned);
    QCOMPARE(rig.survey->progress().warned, 1);
    QCOMPARE(rig.storedFingerprints(), 1);  // kept, so nothing is lost; the surveyor decides
    rig.survey->setStabilityThreshold(1.5);
    QCOMPARE(rig.survey->stateOf(row), State::Done);
  }

  void disconnectAbandonsAndResumes() {
    Rig rig;
    QSignalSpy abandoned(rig.survey, &SurveyModel::captureAbandoned);
    QSignalSpy finished(rig.survey, &SurveyModel::captureFinished);
    QVERIFY(rig.survey->clickAt({5.5, 2.5}));
    const int row = rig.survey->capturingRow();
    rig.ticks(10);
    rig.sources.stop();  // the sensor goes away mid-capture
    QCOMPARE(abandoned.count(), 1);
    QVERIFY(abandoned.at(0).at(1).toString().contains(QStringLiteral("Nothing was stored")));
    QCOMPARE(rig.survey->stateOf(row), State::Empty);
    QCOMPARE(rig.survey->pendingRow(), row);
    QVERIFY(!rig.project.hasOpenFile());  // nothing was written at all
    QCOMPARE(rig.project.currentSite()->fingerprints.size(), size_t(0));
    rig.sources.start();  // back: the capture restarts by itself, from zero
    QCOMPARE(rig.survey->capturingRow(), row);
    rig.ticks(19);
    QCOMPARE(finished.count(), 0);
    rig.ticks(1);
    QCOMPARE(finished.count(), 1);
    QCOMPARE(rig.storedFingerprints(), 1);
    QCOMPARE(rig.project.currentSite()->fingerprints.back().sample_count, 20);
  }

  void stalledSensorAbandons() {
    Rig rig;
    rig.survey->session()->setStallTimeout(50);
    QSignalSpy abandoned(rig.survey, &SurveyModel::captureAbandoned);
    QVERIFY(rig.survey->clickAt({5.5, 3.5}));
    // The sensor still says "streaming" but no sample reaches the capture any more.
    rig.sources.source()->blockSignals(true);
    QVERIFY(abandoned.wait(2000));
    rig.sources.source()->blockSignals(false);
    QVERIFY(abandoned.at(0).at(1).toString().contains(QStringLiteral("stopped sending")));
  }

  void walkIsRecordedStoredAndBinned() {
    Rig rig;
    models::SurveyWalkModel walks(&rig.project, &rig.sources);
    QVERIFY(walks.start());
    rig.sim->setPath({{0.5, 0.5}, {5.5, 0.5}}, 1.0);
    QVERIFY(walks.addWaypoint({0.5, 0.5}) == false);  // no sample yet
    rig.ticks(1);
    QVERIFY(walks.addWaypoint({0.5, 0.5}));
    rig.ticks(50);  // 5 m at 1 m/s and 10 Hz
    QVERIFY(walks.addWaypoint({5.5, 0.5}));
    QVERIFY(walks.finish());
    QCOMPARE(rowsIn(rig.project.filePath(), "SELECT COUNT(*) FROM walks"), 1);
    QCOMPARE(rowsIn(rig.project.filePath(), "SELECT COUNT(*) FROM waypoints"), 2);
    QCOMPARE(rig.project.currentSite()->walks.size(), size_t(1));
    QString summary;
    const int added = walks.binWalks(5, &summary);
    QVERIFY2(added >= 4, qPrintable(summary));
    QCOMPARE(rig.storedFingerprints(), added);
    // Binned fingerprints measure the field where the walk passed.
    const DemoField field(1);
    for (const Fingerprint& fp : rig.project.currentSite()->fingerprints)
      QVERIFY(std::abs(value(fp.mean, Component::F) - field.field_at({fp.position.x, fp.position.y}).norm()) < 3.0);
    rig.project.undoStack()->undo();
    QCOMPARE(rig.storedFingerprints(), 0);
    rig.project.undoStack()->undo();
    QCOMPARE(rowsIn(rig.project.filePath(), "SELECT COUNT(*) FROM walks"), 0);
    // A walk with one waypoint has no ground truth: refused, nothing stored.
    QVERIFY(walks.start());
    rig.ticks(3);
    QVERIFY(walks.addWaypoint({1.0, 1.0}));
    QString why;
    QVERIFY(!walks.finish(&why));
    QVERIFY(why.contains(QStringLiteral("two waypoints")));
  }

  void walkInProgressFollowsARescale() {
    Rig rig;
    models::SurveyWalkModel walks(&rig.project, &rig.sources);
    const lodestone::FloorPlan before = rig.project.currentSite()->site.plan;
    QVERIFY(before.scaled());
    QVERIFY(walks.start());
    rig.ticks(1);
    QVERIFY(walks.addWaypoint({2.0, 1.0}));
    // The Floor plan page re-scales (plan 25 % bigger) while the surveyor walks.
    QVERIFY(rig.project.reframeSite(0, lodestone::with_scale(before, before.metres_per_pixel * 1.25)));
    QCOMPARE(walks.current().waypoints[0].position.x, 2.5);  // the clicked point kept its plan pixel
    QCOMPARE(walks.current().waypoints[0].position.y, 1.25);
    rig.ticks(10);
    QVERIFY(walks.addWaypoint({4.0, 1.25}));
    QVERIFY(walks.finish());
    const lodestone::Walk& stored = rig.project.currentSite()->walks.back();
    QCOMPARE(stored.waypoints[0].position.x, 2.5);
    QCOMPARE(stored.waypoints[1].position.x, 4.0);
  }

  void secondWindowIsRefusedAndReopenSeesEveryCell() {
    Rig rig;
    QVERIFY(rig.survey->clickAt({3.5, 2.5}));
    rig.ticks(20);
    const QString path = rig.project.filePath();
    // Another Lodestone process is refused, and says why.
    QProcess other;
    other.start(QStringLiteral(LODESTONE_RECORDER_HELPER), {QStringLiteral("--open"), path});
    QVERIFY(other.waitForFinished(10000));
    QCOMPARE(other.exitCode(), 3);
    QVERIFY(QString::fromUtf8(other.readAllStandardError()).contains(QStringLiteral("open in another Lodestone window")));
    QString error;
    // Save As moves the survey to a named file and continues there.
    const QString named = rig.dir.filePath(QStringLiteral("house.lodestone"));
    QVERIFY(rig.project.saveFile(named, &error));
    QVERIFY(!QFile::exists(path));  // the autosave's content lives in the named file now
    QVERIFY(rig.survey->clickAt({4.5, 2.5}));
    rig.ticks(20);
    QCOMPARE(rowsIn(named, "SELECT COUNT(*) FROM fingerprints"), 2);
    rig.project.undoStack()->undo();
    QCOMPARE(rowsIn(named, "SELECT COUNT(*) FROM fingerprints"), 1);
    rig.project.setProject(emptyHouse());  // closes the file
    ProjectModel reopened;
    QVERIFY(reopened.loadFile(named, &error));
    QCOMPARE(reopened.currentSite()->fingerprints.size(), size_t(1));
  }
};

QTEST_GUILESS_MAIN(TestSurveyModel)
#include "test_survey_model.moc"
