// The SLAM page offscreen: the demo robot run through the buttons, the map view and the
// Figure-18 charts fed from the model, a replayed Kok-Solin walk, export; screenshots saved to
// ${build}/screenshots for review.
#include <QComboBox>
#include <QDir>
#include <QFile>
#include <QLabel>
#include <QPushButton>
#include <QTemporaryDir>
#include <QtCharts/QScatterSeries>
#include <QtTest>

#include "project_model.h"
#include "slam_map_view.h"
#include "slam_match_charts.h"
#include "slam_model.h"
#include "slam_page.h"
#include "slam_params_panel.h"
#include "source_manager.h"

using namespace lodestone;

class TestSlamPage : public QObject {
  Q_OBJECT

  void grab(QWidget* w, const QString& name) {
    QDir().mkpath(QStringLiteral(LODESTONE_SCREENSHOT_DIR));
    const QString path = QStringLiteral(LODESTONE_SCREENSHOT_DIR "/") + name;
    QVERIFY(w->grab().save(path));
    qInfo("screenshot: %s", qPrintable(path));
  }

 private slots:
  void robotRunFromTheButtons() {
    models::ProjectModel project;
    project.loadDemo();
    models::SourceManager sources;
    app::SlamPage page(&project, &sources);
    page.resize(1500, 950);
    page.show();
    QVERIFY(QTest::qWaitForWindowExposed(&page));
    models::SlamModel* model = page.model();
    QVERIFY(model->hasInput());
    QVERIFY(model->input().hasTruth());

    // Table XII defaults on the panel.
    const RatSlamParams shown = page.paramsPanel()->params();
    QCOMPARE(shown.local_view.match_threshold, 0.5);
    QCOMPARE(shown.local_view.recency_samples, 40);
    QCOMPARE(shown.pose_cells.dim_xy, 37);
    QCOMPARE(shown.pose_cells.vt_inject_energy, 0.03);

    // Step once, then run to the end at full speed with Start.
    model->step();
    QCOMPARE(model->position(), std::size_t(1));
    model->setStepsPerSecond(0);
    page.findChild<QPushButton*>(QStringLiteral("slamStart"))->click();
    QVERIFY(model->running());
    QTRY_VERIFY_WITH_TIMEOUT(model->finished(), 60000);
    page.refreshNow();

    const app::SlamMapData& d = page.mapView()->data();
    QCOMPARE(d.experiences, model->experiencePositions());
    QCOMPARE(d.links.size(), qsizetype(model->slam()->experience_map().links().size()));
    QCOMPARE(d.current, model->currentExperience());
    QCOMPARE(d.odometry.size(), qsizetype(model->input().size()));
    QCOMPARE(d.ratslamTruth.size(), qsizetype(model->input().size()));
    const RatSlamReport r = model->report();
    QVERIFY(d.ateRatslam < d.ateOdometry);
    QCOMPARE(d.ateRatslam, r.ate_ratslam_m);
    QCOMPARE(page.templateChart()->points()->count(), int(model->input().size()));
    QCOMPARE(page.experienceChart()->falseMatches()->count(), int(r.false_experience_revisits));
    QVERIFY(page.findChild<QLabel*>(QStringLiteral("slamCounters"))->text().contains(QString::number(r.experiences)));
    QVERIFY(!page.poseCellLabel()->pixmap().isNull());
    grab(&page, QStringLiteral("slam_page_robot.png"));

    QTemporaryDir dir;
    QVERIFY(page.exportTo(dir.path()));
    QVERIFY(QFile::exists(dir.filePath(QStringLiteral("experience_map.json"))));

    // Reset clears the view.
    model->reset();
    page.refreshNow();
    QVERIFY(page.mapView()->data().experiences.isEmpty());
    QCOMPARE(page.templateChart()->points()->count(), 0);
  }

  void thePapersFourRobotRunsAreOffered() {
    models::ProjectModel project;
    project.loadDemo();
    models::SourceManager sources;
    app::SlamPage page(&project, &sources);
    auto* list = page.findChild<QComboBox*>(QStringLiteral("slamSource"));
    QVERIFY(list);
    int offered = 0;
    for (int i = 0; i < list->count(); ++i) offered += list->itemText(i).contains(QStringLiteral("paper Run")) ? 1 : 0;
    QCOMPARE(offered, 4);
    QVERIFY(page.useRobot(3));  // the 30 min all-rooms run: 9001 steps at 5 Hz
    QCOMPARE(page.model()->input().size(), std::size_t(30 * 60 * 5 + 1));
    QVERIFY(page.statusLabel()->text().contains(QStringLiteral("Run 4")));
    QCOMPARE(list->currentIndex(), 4);
  }

  void replayedKokSolinWalk() {
    models::ProjectModel project;
    models::SourceManager sources;
    app::SlamPage page(&project, &sources);
    page.resize(1500, 950);
    QVERIFY(page.useWalkFile(QStringLiteral(LODESTONE_DATASETS "/kok-solin-1d-magslam/square.csv")));
    QVERIFY(page.statusLabel()->text().contains(QStringLiteral("truth-noise")));
    page.model()->runToEnd();
    page.refreshNow();
    QVERIFY(page.mapView()->data().experiences.size() > 5);
    grab(&page, QStringLiteral("slam_page_square.png"));
    // A file that is not a walk: a message, and the loaded walk stays.
    const std::size_t n = page.model()->input().size();
    QVERIFY(!page.useWalkFile(QStringLiteral("/nonexistent/walk.csv")));
    QVERIFY(page.statusLabel()->text().contains(QStringLiteral("/nonexistent/walk.csv")));
    QCOMPARE(page.model()->input().size(), n);
  }
};

QTEST_MAIN(TestSlamPage)
#include "test_slam_page.moc"
