// SlamModel driven on the demo robot run and on the replayed Kok-Solin `square` walk:
// counts grow, the experience map equals the core run_ratslam result for the same input (the model
// adds no maths of its own), the timer runs in batches, reset clears, parameters and export.
#include <cmath>
#include <cstdio>
#include <filesystem>

#include <QFile>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QtTest>

#include "ratslam/ratslam.h"
#include "slam_input.h"
#include "slam_model.h"
#include "source_manager.h"

using namespace lodestone;
using lodestone::models::SlamInput;
using lodestone::models::SlamModel;

namespace {

RobotRun shortRun(int laps) {
  RobotRunOptions o;
  o.laps = laps;
  return make_robot_run(DemoField{}, o);
}

// The same input through the core alone.
RatSlam coreRun(const SlamInput& in, const RatSlamParams& p) {
  RatSlam slam(p, make_magnetic_local_view(p.local_view));
  run_ratslam(slam, in.t, in.odometry.steps, &in.samples);
  return slam;
}

void compareMaps(const SlamModel& model, const RatSlam& ref) {
  const auto& a = model.slam()->experience_map().experiences();
  const auto& b = ref.experience_map().experiences();
  QCOMPARE(a.size(), b.size());
  const QVector<QPointF> pos = model.experiencePositions();
  for (std::size_t i = 0; i < a.size(); ++i) {
    QCOMPARE(pos[qsizetype(i)].x(), b[i].map.x);  // bit-identical: same code, same order
    QCOMPARE(pos[qsizetype(i)].y(), b[i].map.y);
    QCOMPARE(a[i].template_id, b[i].template_id);
  }
  QCOMPARE(model.slam()->experience_map().links().size(), ref.experience_map().links().size());
  QCOMPARE(model.linkLines().size(), qsizetype(ref.experience_map().links().size()));
  QCOMPARE(model.currentExperience(), int(*ref.experience_map().current()));
}

}  // namespace

class TestSlamModel : public QObject {
  Q_OBJECT

 private slots:
  void robotRunGrowsAndEqualsTheCore() {
    const SlamInput in = models::robotRunInput(shortRun(4));
    QVERIFY(in.hasTruth());
    SlamModel model;
    model.setInput(in);
    QCOMPARE(model.position(), std::size_t(0));
    QCOMPARE(model.advance(300), std::size_t(300));
    const RatSlamReport early = model.report();
    QVERIFY(early.templates > 0);
    QVERIFY(early.experiences > 0);
    model.runToEnd();
    QVERIFY(model.finished());
    const RatSlamReport r = model.report();
    QVERIFY(r.templates > early.templates);
    QVERIFY(r.experiences > early.experiences);
    QVERIFY(r.links >= r.experiences - 1);
    QVERIFY(r.loop_closures > 0);
    std::printf("SlamModel on the demo robot: %zu steps, templates %zu, experiences %zu, links %zu, loop closures %zu, "
                "ATE odometry %.3f m, RatSLAM %.3f m\n",
                r.steps, r.templates, r.experiences, r.links, r.loop_closures, r.ate_odometry_m, r.ate_ratslam_m);
    QVERIFY(r.ate_ratslam_m < r.ate_odometry_m);

    const RatSlam ref = coreRun(in, RatSlamParams{});
    compareMaps(model, ref);
    const RatSlamReport rr = make_report(ref, in.truth);
    QCOMPARE(r.ate_ratslam_m, rr.ate_ratslam_m);
    QCOMPARE(r.ate_odometry_m, rr.ate_odometry_m);

    // Figure 18 series: one point per step with a view; false marks as the core counts them.
    const models::SlamMatchSeries m = model.matchSeries();
    QCOMPARE(m.templates.size(), qsizetype(in.size()));
    QCOMPARE(m.falseTemplates.size(), qsizetype(rr.false_template_matches));
    QCOMPARE(m.falseExperiences.size(), qsizetype(rr.false_experience_revisits));
    QCOMPARE(m.templates.back().y(), double(*ref.trace().back().template_id));
    // Paths and the truth aligned onto them.
    QCOMPARE(model.odometryPath().size(), qsizetype(in.size()));
    QCOMPARE(model.odometryPath().back().x(), ref.trace().back().odometry.x);
    QCOMPARE(model.ratslamPath().size(), qsizetype(in.size()));
    QCOMPARE(model.truthAlignedTo(model.ratslamPath()).size(), qsizetype(in.size()));
    // Pose cells: dim_xy square, not blank.
    const QImage img = model.poseCellImage();
    QCOMPARE(img.width(), RatSlamParams{}.pose_cells.dim_xy);
    QVERIFY(img.pixel(0, 0) != img.pixel(int(model.slam()->pose_cells().best().x),
                                         img.height() - 1 - int(model.slam()->pose_cells().best().y)));

    model.reset();
    QCOMPARE(model.position(), std::size_t(0));
    QVERIFY(model.experiencePositions().isEmpty());
    QVERIFY(model.matchSeries().templates.isEmpty());
    QCOMPARE(model.report().templates, std::size_t(0));
    QVERIFY(!model.finished());
  }

  void timerRunsInBatchesToTheEnd() {
    SlamModel model;
    model.setInput(models::robotRunInput(shortRun(1)));
    QSignalSpy updates(&model, &SlamModel::updated);
    QSignalSpy states(&model, &SlamModel::stateChanged);
    model.setStepsPerSecond(0);  // as fast as possible, still in budgeted batches
    model.start();
    QVERIFY(model.running());
    QTRY_VERIFY_WITH_TIMEOUT(model.finished(), 30000);
    QVERIFY(!model.running());
    QVERIFY(states.count() >= 2);  // started, finished
    QVERIFY(updates.count() >= 1);
    const RatSlam ref = coreRun(model.input(), RatSlamParams{});
    compareMaps(model, ref);

    // A chosen speed: 50 steps/s for 0.3 s runs about 15 steps, not the whole input.
    model.reset();
    model.setStepsPerSecond(50);
    model.start();
    QTest::qWait(300);
    model.pause();
    QVERIFY(model.position() > 0);
    QVERIFY(model.position() < 60);
    QVERIFY(!model.running());
  }

  void kokSolinWalkEqualsTheCore() {
    const QString path = QStringLiteral(LODESTONE_DATASETS "/kok-solin-1d-magslam/square.csv");
    QVERIFY2(QFile::exists(path), qPrintable(path));
    QString error;
    OdometrySource used = OdometrySource::Columns;
    const auto in = models::walkFileInput(path, std::nullopt, OdometryParams{}, &error, &used);
    QVERIFY2(in, qPrintable(error));
    QCOMPARE(used, OdometrySource::TruthNoise);  // no v, w columns: simulated from truth, and labelled so
    QCOMPARE(in->provenance.odometry_source, std::string("truth-noise"));
    QVERIFY(in->hasTruth());
    SlamModel model;
    model.setInput(*in);
    model.advance(in->size() / 3);
    const std::size_t e1 = model.report().experiences;
    model.runToEnd();
    const RatSlamReport r = model.report();
    QVERIFY(r.experiences > e1);
    std::printf("SlamModel on Kok-Solin square (truth-noise odometry): templates %zu, experiences %zu, loop closures %zu, "
                "ATE odometry %.3f m, RatSLAM %.3f m\n",
                r.templates, r.experiences, r.loop_closures, r.ate_odometry_m, r.ate_ratslam_m);
    compareMaps(model, coreRun(*in, RatSlamParams{}));

    // Wheel odometry needs v, w columns: a clear message, no input change.
    QVERIFY(!models::walkFileInput(path, OdometrySource::Columns, OdometryParams{}, &error));
    QVERIFY(error.contains(QStringLiteral("v")));
    QVERIFY(!models::walkFileInput(QStringLiteral("/nonexistent/walk.csv"), std::nullopt, OdometryParams{}, &error));
    QVERIFY(error.contains(QStringLiteral("/nonexistent/walk.csv")));
  }

  void parametersApplyAtResetAndAreExported() {
    SlamModel model;
    model.setInput(models::robotRunInput(shortRun(1)));
    RatSlamParams p;
    p.pose_cells.dim_xy = 21;
    QVERIFY(model.setParams(p));
    QVERIFY(!model.paramsPending());  // not started: applied at once
    QCOMPARE(model.runParams().pose_cells.dim_xy, 21);
    QCOMPARE(model.poseCellImage().width(), 21);
    model.advance(50);
    p.pose_cells.dim_xy = 31;
    QVERIFY(model.setParams(p));
    QVERIFY(model.paramsPending());
    QCOMPARE(model.runParams().pose_cells.dim_xy, 21);  // the run keeps its parameters
    model.reset();
    QCOMPARE(model.runParams().pose_cells.dim_xy, 31);
    RatSlamParams bad = p;
    bad.local_view.match_threshold = 0.0;
    QString error;
    QVERIFY(!model.setParams(bad, &error));
    QVERIFY(!error.isEmpty());
    QCOMPARE(model.params().local_view.match_threshold, 0.5);

    QTemporaryDir dir;
    QVERIFY(!model.exportRun(dir.path(), &error));  // nothing run yet
    model.advance(200);
    QVERIFY2(model.exportRun(dir.path(), &error), qPrintable(error));
    for (const char* f : {"experience_map.json", "experiences.csv", "links.csv", "trajectories.csv", "matches.csv",
                          "params.json", "summary.json"})
      QVERIFY2(QFile::exists(dir.filePath(QString::fromLatin1(f))), f);
    QFile params(dir.filePath(QStringLiteral("params.json")));
    QVERIFY(params.open(QIODevice::ReadOnly));
    const RatSlamParams back = params_from_json(params.readAll().toStdString(), "params.json");
    QCOMPARE(back.pose_cells.dim_xy, 31);
  }

  void liveSourcesAreExplained() {
    models::SourceManager sources;
    const QString why = SlamModel::liveSourceUnavailableReason(&sources);
    QVERIFY(why.contains(QStringLiteral("odometry")));
    QVERIFY(why.contains(QStringLiteral("replay")));
  }
};

QTEST_GUILESS_MAIN(TestSlamModel)
#include "test_slam_model.moc"
