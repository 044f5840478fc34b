// The Survey page in the main window, offscreen, with the simulator as the active sensor: three
// clicks on the demo house capture three cells (200 samples each), one is undone, and then the
// project file holds exactly the two others and the heatmap pixels inside each captured cell carry
// the colour of that cell's F. Screenshots of the page mid-capture and after are saved for review.
#include <cmath>

#include <QAction>
#include <QDir>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QTemporaryDir>
#include <QUndoStack>
#include <QtTest>

#include <sqlite3.h>

#include "capture_session.h"
#include "floor_plan_view.h"
#include "heatmap_model.h"
#include "main_window.h"
#include "project_model.h"
#include "sim/demo_site.h"
#include "simulated_source.h"
#include "source_manager.h"
#include "survey_cell_layer.h"
#include "survey_guidance_model.h"
#include "survey_model.h"
#include "survey_page.h"

using namespace lodestone;
using State = models::SurveyModel::CellState;

namespace {

qint64 count(const QString& file, const QString& sql) {
  sqlite3* db = nullptr;
  sqlite3_stmt* st = nullptr;
  qint64 n = -1;
  if (sqlite3_open_v2(file.toUtf8().constData(), &db, SQLITE_OPEN_READONLY, nullptr) == SQLITE_OK &&
      sqlite3_prepare_v2(db, sql.toUtf8().constData(), -1, &st, nullptr) == SQLITE_OK && sqlite3_step(st) == SQLITE_ROW)
    n = sqlite3_column_int64(st, 0);
  sqlite3_finalize(st);
  sqlite3_close(db);
  return n;
}

QColor heatmapPixel(const models::HeatmapModel& h, const QPointF& site) {
  const QRectF r = h.siteRect();
  const QImage& img = h.image();
  const int px = static_cast<int>((site.x() - r.left()) / r.width() * img.width());
  const int py = static_cast<int>((r.bottom() - site.y()) / r.height() * img.height());
  return img.valid(px, py) ? img.pixelColor(px, py) : QColor();
}

bool close(const QColor& a, const QColor& b, int tol) {
  return std::abs(a.red() - b.red()) <= tol && std::abs(a.green() - b.green()) <= tol &&
         std::abs(a.blue() - b.blue()) <= tol;
}

}  // namespace

class TestSurveyPage : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() {
    QStandardPaths::setTestModeEnabled(true);
    QVERIFY(dir_.isValid());
    project_.setAutosaveFolder(dir_.path());
    // The demo house before its survey: plan, rooms and obstacles, no fingerprints yet.
    Project p = make_demo_project();
    p.sites[0].fingerprints.clear();
    p.sites[0].walks.clear();
    p.sites.resize(1);  // the house only, so the file's fingerprint count is the survey's
    project_.setProject(std::move(p));
    window_ = std::make_unique<app::MainWindow>(&project_);
    window_->resize(1400, 860);
    window_->show();
    QVERIFY(QTest::qWaitForWindowExposed(window_.get()));
    page_ = window_->findChild<app::SurveyPage*>(QStringLiteral("surveyPage"));
    QVERIFY(page_);
    window_->showPage(page_);
    sensors::SimulationParams sim;
    sim.rate_hz = 400.0;  // the paper's 200 samples per cell in half a second
    window_->sources()->setSource(std::make_unique<sensors::SimulatedSource>(sim));
    window_->sources()->start();
    QDir().mkpath(QStringLiteral(LODESTONE_SCREENSHOT_DIR));
    QTest::qWait(50);
  }

  void threeClicksCaptureThreeCells() {
    models::SurveyModel* survey = page_->survey();
    QCOMPARE(survey->samplesPerCapture(), 200);
    app::FloorPlanView* view = page_->view();
    const QList<QPointF> clicks = {{3.4, 2.7}, {6.2, 2.4}, {9.6, 4.3}};
    for (const QPointF& site : clicks) {
      const int row = survey->rowAt(site);
      QVERIFY2(row >= 0, "the demo house has a cell there");
      rows_ << row;
      const QPoint at = view->mapFromScene(app::FloorPlanView::toScene(site));
      QTest::mouseClick(view->viewport(), Qt::LeftButton, {}, at);
      QTRY_COMPARE_WITH_TIMEOUT(survey->stateOf(row), State::Capturing, 2000);
      if (rows_.size() == 2) {
        QTRY_VERIFY_WITH_TIMEOUT(survey->session()->collected() > 60, 5000);
        QVERIFY(page_->findChild<QLabel*>(QStringLiteral("surveyHoldStill"))->isVisible());
        QVERIFY(page_->grab().save(QStringLiteral(LODESTONE_SCREENSHOT_DIR "/survey_page_capturing.png")));
      }
      QTRY_VERIFY_WITH_TIMEOUT(survey->stateOf(row) == State::Done || survey->stateOf(row) == State::Warned, 15000);
      QCOMPARE(survey->centreOf(row), QPointF(std::floor(site.x()) + 0.5, std::floor(site.y()) + 0.5));  // snapped
    }
    QCOMPARE(project_.currentSite()->fingerprints.size(), size_t(3));
    QCOMPARE(survey->progress().done, 3);
    QVERIFY(page_->findChild<QLabel*>(QStringLiteral("surveyProgress"))->text().startsWith(QStringLiteral("3 of ")));
    QVERIFY(count(project_.filePath(), QStringLiteral("SELECT COUNT(*) FROM fingerprints")) == 3);
  }

  void guidanceFollowsTheCaptures() {
    // Three cells make a Gaussian-process map: the confidence is a share of the house and the
    // next cells are ringed on the plan, none of them a captured cell.
    models::SurveyGuidanceModel* guidance = page_->guidance();
    QVERIFY2(guidance->hasMap(), qPrintable(guidance->mapMessage()));
    QCOMPARE(guidance->cellsMeasured(), 3);
    QVERIFY(guidance->coveragePct() > 0.0 && guidance->coveragePct() < 50.0);
    QVERIFY(page_->findChild<QLabel*>(QStringLiteral("surveyConfidence"))->text().contains(QStringLiteral("%")));
    const QString next = page_->findChild<QLabel*>(QStringLiteral("surveyNextCells"))->text();
    QVERIFY2(next.contains(QStringLiteral("1. ")), qPrintable(next));
    QCOMPARE(page_->cellLayer()->suggestions().size(), guidance->count());
    for (const auto& s : guidance->suggestions())
      for (int row : rows_) QVERIFY(page_->survey()->centreOf(row) != s.position);
    auto* show = page_->findChild<QPushButton*>(QStringLiteral("surveyShowNext"));
    show->click();
    QVERIFY(page_->findChild<QLabel*>(QStringLiteral("surveyNextCells"))->text().isEmpty());
    QVERIFY(page_->cellLayer()->suggestions().isEmpty());
    QVERIFY(page_->grab().save(QStringLiteral(LODESTONE_SCREENSHOT_DIR "/survey_page_guidance_hidden.png")));
    show->click();
    QVERIFY(page_->grab().save(QStringLiteral(LODESTONE_SCREENSHOT_DIR "/survey_page_guidance.png")));
  }

  void undoRemovesTheLastCapture() {
    auto* undo = page_->findChild<QAction*>(QStringLiteral("surveyUndo"));
    QVERIFY(undo && undo->isEnabled());
    QVERIFY(undo->text().contains(QStringLiteral("Capture")));
    undo->trigger();
    models::SurveyModel* survey = page_->survey();
    QCOMPARE(survey->stateOf(rows_[2]), State::Empty);
    QCOMPARE(project_.currentSite()->fingerprints.size(), size_t(2));
    const QString file = project_.filePath();
    QCOMPARE(count(file, QStringLiteral("SELECT COUNT(*) FROM fingerprints")), 2);
    QCOMPARE(count(file, QStringLiteral("SELECT COUNT(*) FROM fingerprint_samples WHERE sample_count = 200")), 2);
    for (int k = 0; k < 2; ++k) {
      const QPointF c = survey->centreOf(rows_[k]);
      QCOMPARE(count(file, QStringLiteral("SELECT COUNT(*) FROM fingerprints WHERE x = %1 AND y = %2").arg(c.x()).arg(c.y())), 1);
    }
    const QPointF gone = survey->centreOf(rows_[2]);
    QCOMPARE(count(file, QStringLiteral("SELECT COUNT(*) FROM fingerprints WHERE x = %1 AND y = %2").arg(gone.x()).arg(gone.y())), 0);
  }

  void heatmapCellsCarryTheirColour() {
    models::HeatmapModel* heat = page_->heatmap();
    QVERIFY(heat->hasData());
    models::SurveyModel* survey = page_->survey();
    QTest::qWait(50);
    const QImage shot = page_->view()->viewport()->grab().toImage();
    for (int k = 0; k < 2; ++k) {
      const QPointF c = survey->centreOf(rows_[k]);
      const auto* site = project_.currentSite();
      const auto& fp = site->fingerprints[static_cast<size_t>(k)];
      const QColor want = heat->colorForValue(value(fp.mean, Component::F));
      // Inside the cell, away from its centre marker and its outline.
      for (const QPointF& d : {QPointF(0.25, 0.25), QPointF(-0.25, -0.2), QPointF(0.2, -0.25)}) {
        const QColor got = heatmapPixel(*heat, c + d);
        QVERIFY2(got.isValid() && got.alpha() == 255 && close(got, want, 1),
                 qPrintable(QStringLiteral("heatmap %1 want %2").arg(got.name(), want.name())));
        const QPoint on = page_->view()->mapFromScene(app::FloorPlanView::toScene(c + d));
        QVERIFY2(close(shot.pixelColor(on), want, 12),
                 qPrintable(QStringLiteral("screen %1 want %2").arg(shot.pixelColor(on).name(), want.name())));
      }
    }
    // The undone cell has no colour of its own any more.
    const QColor undone = heatmapPixel(*heat, survey->centreOf(rows_[2]) + QPointF(0.25, 0.25));
    QVERIFY(!undone.isValid() || undone.alpha() == 0 ||
            !close(undone, heat->colorForValue(heat->valueAt(survey->centreOf(rows_[0]))), 0));
    QVERIFY(page_->grab().save(QStringLiteral(LODESTONE_SCREENSHOT_DIR "/survey_page.png")));
    QVERIFY(window_->grab().save(QStringLiteral(LODESTONE_SCREENSHOT_DIR "/survey_window.png")));
  }

  void cleanupTestCase() { window_.reset(); }

 private:
  QTemporaryDir dir_;
  models::ProjectModel project_;
  std::unique_ptr<app::MainWindow> window_;
  app::SurveyPage* page_ = nullptr;
  QList<int> rows_;
};

QTEST_MAIN(TestSurveyPage)
#include "test_survey_page.moc"
