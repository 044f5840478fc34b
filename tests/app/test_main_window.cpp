// The main window on the demo project, offscreen: every fingerprint is one coloured cell in the
// floor-plan scene with viridis of its F, the evaluation table shows core's F mean, and both pages
// are grabbed to PNG for a human look.
#include <cmath>

#include <QApplication>
#include <QStatusBar>
#include <QAction>
#include <QDir>
#include <QFile>
#include <QMessageBox>
#include <QTemporaryDir>
#include <QTimer>
#include <QGraphicsPixmapItem>
#include <QLabel>
#include <QtCharts/QLineSeries>
#include <QTableView>
#include <QtTest>

#include "color_legend.h"
#include "error_cdf_chart.h"
#include "evaluation_model.h"
#include "evaluation_page.h"
#include "field/colormap.h"
#include "fingerprint/evaluation.h"
#include "fingerprint/fingerprint_db.h"
#include "floor_plan_page.h"
#include "floor_plan_view.h"
#include "heatmap_model.h"
#include "main_window.h"
#include "project_model.h"

using namespace lodestone;

class TestMainWindow : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() {
    project_.loadDemo();
    window_ = std::make_unique<app::MainWindow>(&project_);
    window_->resize(1280, 800);
    window_->show();
    QVERIFY(QTest::qWaitForWindowExposed(window_.get()));
    QDir().mkpath(QStringLiteral(LODESTONE_SCREENSHOT_DIR));
  }

  void statusBarNamesTheSite() {
    QCOMPARE(window_->windowTitle(), QStringLiteral("Lodestone demo \u2014 Lodestone"));
    const auto* sd = project_.currentSite();
    QVERIFY(sd);
    const QString status = window_->findChild<QLabel*>(QStringLiteral("siteStatus"))->text();
    QVERIFY2(status.contains(QString::number(sd->fingerprints.size())), qPrintable(status));
    QVERIFY(status.contains(QStringLiteral("House")));
  }

  void oneColouredCellPerFingerprint() {
    app::FloorPlanPage* page = window_->floorPlanPage();
    window_->showPage(page);
    QTest::qWait(50);
    const QGraphicsPixmapItem* item = page->view()->heatmapItem();
    QVERIFY(item && item->isVisible());
    const QImage img = item->pixmap().toImage();
    const models::HeatmapModel* heat = page->heatmapModel();
    const auto& fps = project_.currentSite()->fingerprints;
    const double lo = heat->rangeMin(), hi = heat->rangeMax();
    int coloured = 0;
    for (const auto& fp : fps) {
      // site -> scene (y flipped) -> pixmap pixel, exactly as the view placed it.
      const QPointF scene = app::FloorPlanView::toScene(QPointF(fp.position.x, fp.position.y));
      const QPointF px = item->mapFromScene(scene);
      const QColor got = img.pixelColor(static_cast<int>(std::floor(px.x())), static_cast<int>(std::floor(px.y())));
      const double f = fp.mean[static_cast<int>(Component::F)];
      const Rgba want = viridis((f - lo) / (hi - lo));
      const bool match = got.alpha() == 255 && std::abs(got.red() - want.r) <= 1 &&
                         std::abs(got.green() - want.g) <= 1 && std::abs(got.blue() - want.b) <= 1;
      QVERIFY2(match, qPrintable(QStringLiteral("cell at (%1, %2): got %3, want rgb(%4, %5, %6)")
                                     .arg(fp.position.x).arg(fp.position.y).arg(got.name())
                                     .arg(want.r).arg(want.g).arg(want.b)));
      ++coloured;
    }
    QCOMPARE(coloured, static_cast<int>(fps.size()));
    // The pixmap covers the site in metres: it spans the heatmap's site rectangle in the scene.
    const QRectF placed = item->sceneBoundingRect();
    const QRectF site = heat->siteRect();
    QVERIFY(std::abs(placed.left() - site.left()) < 1e-9 && std::abs(placed.top() + site.bottom()) < 1e-9);
    QVERIFY(std::abs(placed.width() - site.width()) < 1e-9 && std::abs(placed.height() - site.height()) < 1e-9);
    // Legend: unit in the title and ticks inside the colour range.
    QCOMPARE(page->legend()->title(), QString::fromUtf8("F [\u00b5T]"));
    QVERIFY(page->legend()->ticks().size() >= 3);
    grab(page, "floor_plan.png");
  }

  void interpolatedMapRenders() {
    app::FloorPlanPage* page = window_->floorPlanPage();
    page->heatmapModel()->setMode(models::HeatmapModel::Mode::Interpolated);
    QVERIFY(page->heatmapModel()->hasData());
    QVERIFY(!page->view()->heatmapItem()->pixmap().isNull());
    grab(page, "floor_plan_idw.png");
    page->heatmapModel()->setMode(models::HeatmapModel::Mode::Cells);
  }

  void evaluationTableShowsCoreMean() {
    app::EvaluationPage* page = window_->evaluationPage();
    window_->showPage(page);
    QTest::qWait(50);
    const auto* sd = project_.currentSite();
    const FingerprintDb db(sd->fingerprints, sd->site);
    LocalizerParams params;  // F, sigma 2 uT: the page's defaults
    const EvaluationResult core = evaluate_fingerprints(db, params, Protocol::LeaveOneOut, false);
    const QAbstractItemModel* table = page->resultsTable()->model();
    const QString shown = table->index(models::EvaluationModel::Mean, 0).data().toString();
    QCOMPARE(shown, QString::number(core.summary.mean_m, 'f', 2));
    QCOMPARE(page->chart()->curveCount(), 3);
    QVERIFY(page->chart()->series(0)->count() > 0);
    grab(page, "evaluation.png");
  }

  void switchingSiteUpdatesPages() {
    project_.setCurrentSiteIndex(1);
    QTest::qWait(50);
    QCOMPARE(window_->floorPlanPage()->view()->heatmapItem()->isVisible(), true);
    grab(window_->evaluationPage(), "evaluation_street.png");
    window_->showPage(window_->floorPlanPage());
    grab(window_->floorPlanPage(), "floor_plan_street.png");
    project_.setCurrentSiteIndex(0);
  }

  void badFileIsAClearErrorNotACrash() {
    if (!models::ProjectModel::canReadWriteFiles()) QSKIP("this build has no project-file support (core/io)");
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("garbage.lodestone"));
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write("not a project at all");
    f.close();
    QString shown;
    QTimer closer;  // dismisses the modal message box once it is up
    closer.setInterval(20);
    connect(&closer, &QTimer::timeout, this, [&] {
      if (auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget())) {
        shown = box->text();
        box->accept();
      }
    });
    closer.start();
    const int before = project_.fingerprintCount();
    QVERIFY(!window_->openFile(path));
    QVERIFY2(!shown.isEmpty(), "the user must be told why the file did not open");
    QCOMPARE(project_.fingerprintCount(), before);
    QCOMPARE(project_.currentSiteName(), QStringLiteral("House"));
  }

  void fileMenuExportsTheDatabaseAndNamesTheFile() {
    if (!models::ProjectModel::canReadWriteFiles()) QSKIP("this build has no project-file support (core/io)");
    auto* action = window_->findChild<QAction*>(QStringLiteral("exportDatabaseAction"));
    QVERIFY(action);
    QVERIFY(action->isEnabled());
    QTemporaryDir dir;
    QString message, error;
    const QString path = dir.filePath(QStringLiteral("house.gpkg"));
    QVERIFY2(window_->exportDatabaseTo(path, QString(), &message, &error), qPrintable(error));
    QVERIFY(QFile::exists(path));
    QVERIFY2(message.contains(QStringLiteral("house.gpkg")), qPrintable(message));
    QCOMPARE(window_->statusBar()->currentMessage(), message);
    QVERIFY(!window_->exportDatabaseTo(dir.filePath(QStringLiteral("house.txt")), QString(), &message, &error));
    QVERIFY(!error.isEmpty());
  }

  void wholeWindow() {
    window_->showPage(window_->floorPlanPage());
    QTest::qWait(50);
    grab(window_.get(), "main_window.png");
  }

  void cleanupTestCase() { window_.reset(); }

 private:
  static void grab(QWidget* w, const char* name) {
    const QString path = QDir(QStringLiteral(LODESTONE_SCREENSHOT_DIR)).filePath(QString::fromLatin1(name));
    QVERIFY2(w->grab().save(path), qPrintable(path));
  }

  models::ProjectModel project_;
  std::unique_ptr<app::MainWindow> window_;
};

QTEST_MAIN(TestMainWindow)
#include "test_main_window.moc"
