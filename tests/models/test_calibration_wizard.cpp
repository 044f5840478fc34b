// CalibrationWizard end to end: a replayed rotation log with the paper's Shimmer offsets goes
// Connect -> Live check -> Rotate -> Review -> Save; the offsets match the truth, Save writes the
// project file and the settings, Cancel stores nothing, and the saved calibration corrects later
// samples while the wizard keeps receiving raw ones.
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>

#include "calibration/calibration_record.h"
#include "calibration_wizard.h"
#include "io/project_file.h"
#include "project_model.h"
#include "replay_source.h"
#include "source_manager.h"
#include "test_calibration_fixture.h"

using lodestone::models::CalibrationStore;
using lodestone::models::CalibrationWizard;
using lodestone::models::MetricLight;
using lodestone::models::ProjectModel;
using lodestone::models::SourceManager;
using lodestone::sensors::ReplaySource;
using Step = CalibrationWizard::Step;

namespace {

// A project file on disk, open in `model`.
void openEmptyProject(ProjectModel& model, const QString& path) {
  lodestone::Project p;
  p.name = "calibration test";
  lodestone::save_project(p, path.toStdString());
  QString error;
  QVERIFY2(model.loadFile(path, &error), qPrintable(error));
}

// Plays the still part through the live check and the rotation through the Rotate step: the
// switch happens inside the last still sample's delivery, so no timing is involved.
void runToReview(SourceManager& sources, CalibrationWizard& wizard, ReplaySource* replay) {
  int seen = 0;
  const auto c = QObject::connect(&sources, &SourceManager::rawSampleReceived, &wizard, [&] {
    if (++seen == calib_test::kStillSamples && wizard.step() == Step::LiveCheck) wizard.startRotation();
  });
  QSignalSpy finished(replay, &ReplaySource::finished);
  wizard.begin();
  QCOMPARE(wizard.step(), Step::LiveCheck);
  QVERIFY(finished.wait(10000));
  QObject::disconnect(c);
  QCOMPARE(wizard.step(), Step::Rotate);
  QCOMPARE(wizard.points().size(), std::size_t(calib_test::kRotationSamples));
  wizard.finishRotation();
  QCOMPARE(wizard.step(), Step::Review);
}

}  // namespace

class TestCalibrationWizard : public QObject {
  Q_OBJECT

  QTemporaryDir dir_;

 private slots:
  void initTestCase() {
    QVERIFY(dir_.isValid());
    calib_test::useTemporarySettings(dir_);
  }
  void init() { QSettings().clear(); }

  void connectNeedsASensor() {
    SourceManager sources;
    CalibrationWizard wizard(&sources, nullptr);
    QSignalSpy errors(&wizard, &CalibrationWizard::errorOccurred);
    wizard.begin();
    QCOMPARE(wizard.step(), Step::Connect);
    QCOMPARE(errors.count(), 1);
  }

  void liveCheckReadsTheFieldAndItsRange() {
    SourceManager sources;
    lodestone::Walk walk = calib_test::rotationWalk();
    walk.samples.resize(calib_test::kStillSamples);
    auto replay = std::make_unique<ReplaySource>(walk);
    replay->setSpeed(0.0);
    ReplaySource* r = replay.get();
    sources.setSource(std::move(replay));
    CalibrationWizard wizard(&sources, nullptr);
    QSignalSpy finished(r, &ReplaySource::finished);
    wizard.begin();
    QVERIFY(finished.wait(10000));
    // Level in the demo field (48.7 uT) plus the Shimmer offset: |raw| is the offset-shifted field.
    const lodestone::Vec3 b = lodestone::RotationOptions{}.field_world + lodestone::kShimmerOffsetUt;
    QVERIFY2(std::abs(wizard.liveFieldUt() - b.norm()) < 0.5, qPrintable(QString::number(wizard.liveFieldUt())));
    QVERIFY(wizard.liveFieldInRange());
    QVERIFY(wizard.hint().contains(QStringLiteral("Rotate")));
    // A magnet next to the sensor: |B| of 120 uT is out of range and says so.
    lodestone::Walk strong = walk;
    for (auto& s : strong.samples) s.mag *= 2.0;
    sources.setSource(std::make_unique<ReplaySource>(strong));
    auto* r2 = static_cast<ReplaySource*>(sources.source());
    r2->setSpeed(0.0);
    QCOMPARE(wizard.step(), Step::Connect);  // the sensor changed: restarted
    QSignalSpy finished2(r2, &ReplaySource::finished);
    wizard.begin();
    QVERIFY(finished2.wait(10000));
    QVERIFY(!wizard.liveFieldInRange());
    QVERIFY(wizard.fieldMessage().contains(QStringLiteral("outside")));
  }

  void replayedRotationReachesReviewAndSaves() {
    const QString path = dir_.filePath(QStringLiteral("wizard.lodestone"));
    QString sensorId;
    {
      ProjectModel project;
      openEmptyProject(project, path);
      SourceManager sources;
      auto replay = std::make_unique<ReplaySource>(calib_test::rotationWalk());
      replay->setSpeed(0.0);
      ReplaySource* r = replay.get();
      sources.setSource(std::move(replay));
      sensorId = sources.sourceId();
      CalibrationWizard wizard(&sources, &project);
      runToReview(sources, wizard, r);

      const auto& result = wizard.result();
      QVERIFY(result.has_value());
      QVERIFY2(result->accepted, qPrintable(wizard.shortfalls().join("; ")));
      const lodestone::Vec3 err = result->calibration.offset - lodestone::kShimmerOffsetUt;
      QVERIFY2(err.cwiseAbs().maxCoeff() < 0.2, qPrintable(QString("offset error %1 %2 %3").arg(err.x()).arg(err.y()).arg(err.z())));
      for (const MetricLight& m : wizard.lights()) QCOMPARE(m.colour, MetricLight::Colour::Green);
      // Review data: before/after circles on the same axes, the after one centred on 0.
      const auto xy = wizard.projection(lodestone::RotationPlane::XY);
      QCOMPARE(xy.raw.size(), std::size_t(calib_test::kRotationSamples));
      QCOMPARE(xy.corrected.size(), xy.raw.size());
      QVERIFY(xy.before && xy.after);
      QVERIFY(std::abs(xy.before->centre.x() - 15.0) < 0.2 && std::abs(xy.before->centre.y() - 7.25) < 0.2);
      QCOMPARE(xy.after->centre, QPointF(0, 0));
      QCOMPARE(wizard.coverage().empty(), 0);

      QVERIFY(!sources.isCalibrated());
      wizard.save();
      QCOMPARE(wizard.step(), Step::Saved);
      // In force at once for the active sensor.
      QVERIFY(sources.isCalibrated());
      QCOMPARE(sources.currentCalibration()->offset, result->calibration.offset);
    }
    // The file, reopened: one calibration with the full record.
    const lodestone::Project loaded = lodestone::load_project(path.toStdString());
    QCOMPARE(loaded.calibrations.size(), std::size_t(1));
    const lodestone::CalibrationRecord& rec = loaded.calibrations.front();
    QCOMPARE(QString::fromStdString(rec.sensor_id), sensorId);
    QVERIFY((rec.offset - lodestone::kShimmerOffsetUt).cwiseAbs().maxCoeff() < 0.2);
    QVERIFY(rec.accepted);
    QVERIFY(!rec.model_key.empty() && !rec.model_reason.empty());
    QVERIFY(rec.gaps_pct < 15.0 && rec.variance_pct < 4.5 && rec.wobble_pct < 4.0 && rec.fit_error_pct < 5.0);
    QCOMPARE(rec.sample_count, calib_test::kRotationSamples);
    // The settings, for this sensor id.
    const auto fromSettings = CalibrationStore::fromSettings(sensorId);
    QVERIFY(fromSettings.has_value());
    QVERIFY((fromSettings->offset - rec.offset).norm() < 1e-9);
    QCOMPARE(fromSettings->model_key, rec.model_key);
  }

  void planarRotationGivesTheCircleOfFigure2() {
    // The paper's procedure: one turn in the x'y' plane about z'. The circle's centre is the x'y'
    // offset; z' stays unknown and is stored as such.
    lodestone::SyntheticSensor sensor;
    sensor.offset = lodestone::kShimmerOffsetUt;
    lodestone::RotationOptions options;
    options.coverage = lodestone::RotationCoverage::Plane;
    options.samples = 400;
    lodestone::Walk walk;
    walk.name = "shimmer x'y' turn";
    walk.samples = lodestone::synthetic_static(sensor, Eigen::Quaterniond::Identity(), options.field_world, 10);
    for (lodestone::RawSample s : lodestone::synthetic_rotation(sensor, options)) {
      s.t += 1.0;
      walk.samples.push_back(s);
    }
    SourceManager sources;
    auto replay = std::make_unique<ReplaySource>(walk);
    replay->setSpeed(0.0);
    ReplaySource* r = replay.get();
    sources.setSource(std::move(replay));
    CalibrationWizard wizard(&sources, nullptr);
    int seen = 0;
    connect(&sources, &SourceManager::rawSampleReceived, &wizard, [&] {
      if (++seen == 10) wizard.startRotation();
    });
    QSignalSpy finished(r, &ReplaySource::finished);
    wizard.begin();
    QVERIFY(finished.wait(10000));
    wizard.finishRotation();
    QCOMPARE(wizard.step(), Step::Review);
    const auto& result = wizard.result();
    QCOMPARE(result->calibration.model, lodestone::CalibrationModel::Circle);
    QVERIFY(std::abs(result->calibration.offset.x() - 15.0) < 0.2 && std::abs(result->calibration.offset.y() - 7.25) < 0.2);
    QVERIFY(!result->calibration.offset_known[2]);
    QVERIFY(wizard.projection(lodestone::RotationPlane::XY).before.has_value());
    QVERIFY(!wizard.projection(lodestone::RotationPlane::XZ).before.has_value());  // no circle there
    QCOMPARE(wizard.coverage().kind, lodestone::CoverageKind::Circle);
    QVERIFY2(result->accepted, qPrintable(wizard.shortfalls().join("; ")));
    wizard.save();  // no project: the settings only
    QCOMPARE(wizard.step(), Step::Saved);
    const auto stored = CalibrationStore::fromSettings(sources.sourceId());
    QVERIFY(stored && !stored->offset_known[2] && stored->model_key == "circle");
  }

  void cancelStoresNothing() {
    const QString path = dir_.filePath(QStringLiteral("cancel.lodestone"));
    {
      ProjectModel project;
      openEmptyProject(project, path);
      SourceManager sources;
      auto replay = std::make_unique<ReplaySource>(calib_test::rotationWalk());
      replay->setSpeed(0.0);
      ReplaySource* r = replay.get();
      sources.setSource(std::move(replay));
      CalibrationWizard wizard(&sources, &project);
      runToReview(sources, wizard, r);
      wizard.cancel();
      QCOMPARE(wizard.step(), Step::Connect);
      QVERIFY(!wizard.result().has_value());
      QVERIFY(wizard.points().empty());
      QVERIFY(!sources.isCalibrated());
      QVERIFY(project.project().calibrations.empty());
      QVERIFY(!CalibrationStore::fromSettings(sources.sourceId()).has_value());
    }
    QVERIFY(lodestone::load_project(path.toStdString()).calibrations.empty());
  }

  void savedCalibrationCorrectsLaterSamples() {
    ProjectModel project;
    project.setAutosaveFolder(dir_.filePath(QStringLiteral("autosave")));
    SourceManager sources;
    lodestone::Walk walk = calib_test::rotationWalk();
    auto replay = std::make_unique<ReplaySource>(walk);
    replay->setSpeed(0.0);
    ReplaySource* r = replay.get();
    sources.setSource(std::move(replay));
    CalibrationWizard wizard(&sources, &project);
    runToReview(sources, wizard, r);
    wizard.save();
    QCOMPARE(wizard.step(), Step::Saved);
    const lodestone::Vec3 offset = wizard.result()->calibration.offset;

    // The same sensor again (a new source with the same id): the calibration is found and applied.
    walk.samples.resize(calib_test::kStillSamples);
    sources.setSource(std::make_unique<ReplaySource>(walk));
    QVERIFY(sources.isCalibrated());
    auto* again = static_cast<ReplaySource*>(sources.source());
    again->setSpeed(0.0);
    QSignalSpy corrected(&sources, &SourceManager::sampleReceived);
    QSignalSpy raw(&sources, &SourceManager::rawSampleReceived);
    QSignalSpy finished(again, &ReplaySource::finished);
    sources.start();
    QVERIFY(finished.wait(10000));
    QCOMPARE(corrected.count(), calib_test::kStillSamples);
    QCOMPARE(raw.count(), calib_test::kStillSamples);
    for (int i = 0; i < corrected.count(); ++i) {
      const auto c = corrected.at(i).at(0).value<lodestone::RawSample>();
      const auto u = raw.at(i).at(0).value<lodestone::RawSample>();
      QVERIFY((u.mag - walk.samples[static_cast<std::size_t>(i)].mag).norm() < 1e-12);
      QVERIFY((c.mag - (u.mag - offset)).norm() < 1e-12);
    }
    // Corrected, the still sensor reads the true field (48.7 uT) within the noise.
    const auto last = corrected.last().at(0).value<lodestone::RawSample>();
    QVERIFY2(std::abs(last.mag.norm() - lodestone::RotationOptions{}.field_world.norm()) < 2.0,
             qPrintable(QString::number(last.mag.norm())));
  }
};

QTEST_MAIN(TestCalibrationWizard)
#include "test_calibration_wizard.moc"
