// Calibration records in the project file (full round trip, files that predate the details table)
// and in the settings per sensor id; the SourceManager's hook: hard iron on every sample, soft iron
// only on the heading stream and only when the record allows it.
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>

#include "calibration/calibration_record.h"
#include "calibration_store.h"
#include "io/project_file.h"
#include "io/sqlite_db.h"
#include "replay_source.h"
#include "source_manager.h"
#include "test_calibration_fixture.h"

using lodestone::CalibrationRecord;
using lodestone::models::CalibrationStore;
using lodestone::models::SourceManager;

namespace {

CalibrationRecord softIronRecord(const std::string& sensor) {
  CalibrationRecord r;
  r.sensor_id = sensor;
  r.model = "hard+soft";
  r.offset = lodestone::Vec3(15.0, 7.25, -11.25);
  r.matrix = {1.05, 0.02, 0.0, 0.02, 0.97, 0.01, 0.0, 0.01, 0.98};
  r.field_strength_ut = 48.7;
  r.fit_error_pct = 1.1;
  r.date = 1.7e9;
  r.sample_count = 1000;
  r.model_key = "ellipsoid";
  r.model_reason = "full coverage; the ellipsoid halves the fit error";
  r.gaps_pct = 0.5;
  r.variance_pct = 1.2;
  r.wobble_pct = 0.8;
  r.residual_rms_ut = 0.52;
  r.accepted = true;
  r.offset_known = {true, true, false};
  r.soft_iron_heading_only = true;
  return r;
}

void compareRecords(const CalibrationRecord& a, const CalibrationRecord& b) {
  QCOMPARE(a.sensor_id, b.sensor_id);
  QCOMPARE(a.model, b.model);
  QCOMPARE(a.offset, b.offset);
  QCOMPARE(a.matrix, b.matrix);
  QCOMPARE(a.field_strength_ut, b.field_strength_ut);
  QCOMPARE(a.fit_error_pct, b.fit_error_pct);
  QCOMPARE(a.model_key, b.model_key);
  QCOMPARE(a.model_reason, b.model_reason);
  QCOMPARE(a.gaps_pct, b.gaps_pct);
  QCOMPARE(a.variance_pct, b.variance_pct);
  QCOMPARE(a.wobble_pct, b.wobble_pct);
  QCOMPARE(a.residual_rms_ut, b.residual_rms_ut);
  QCOMPARE(a.accepted, b.accepted);
  QCOMPARE(a.offset_known, b.offset_known);
  QCOMPARE(a.soft_iron_heading_only, b.soft_iron_heading_only);
}

}  // namespace

class TestCalibrationStorage : public QObject {
  Q_OBJECT

  QTemporaryDir dir_;

 private slots:
  void initTestCase() {
    QVERIFY(dir_.isValid());
    calib_test::useTemporarySettings(dir_);
  }

  void projectFileKeepsTheWholeRecord() {
    const std::string path = dir_.filePath(QStringLiteral("full.lodestone")).toStdString();
    CalibrationRecord rec = softIronRecord("serial:/dev/ttyACM0");
    {
      auto file = lodestone::ProjectFile::create(path);
      file.save_calibration(rec);
      QVERIFY(rec.id > 0);
    }
    lodestone::Project loaded = lodestone::load_project(path);
    QCOMPARE(loaded.calibrations.size(), std::size_t(1));
    compareRecords(loaded.calibrations[0], rec);
    // Whole-project save (Save As) keeps it too.
    const std::string copy = dir_.filePath(QStringLiteral("copy.lodestone")).toStdString();
    lodestone::save_project(loaded, copy);
    compareRecords(lodestone::load_project(copy).calibrations.at(0), rec);
  }

  void olderFilesStillOpenAndUpgradeOnWrite() {
    const std::string path = dir_.filePath(QStringLiteral("old.lodestone")).toStdString();
    { auto created = lodestone::ProjectFile::create(path); }
    {
      // A file as schema 1 wrote it before the details table: a calibrations row only.
      lodestone::SqliteDb db(path, lodestone::SqliteDb::Mode::OpenExisting);
      db.exec("DROP TABLE calibration_details;"
              "INSERT INTO calibrations(seq, sensor_id, model, offset_x, offset_y, offset_z, m00, m01, m02, m10, m11, "
              "m12, m20, m21, m22, field_strength_ut, fit_error_pct, date, sample_count) VALUES "
              "(0, 'old', 'hard-iron', 1, 2, 3, 1, 0, 0, 0, 1, 0, 0, 0, 1, 48, 2, 1.6e9, 500)");
      QVERIFY(!db.table_exists("calibration_details"));
    }
    auto file = lodestone::ProjectFile::open(path);
    lodestone::Project p = file.load();
    QCOMPARE(p.calibrations.size(), std::size_t(1));
    const CalibrationRecord& old = p.calibrations[0];
    QCOMPARE(old.offset, lodestone::Vec3(1, 2, 3));
    QVERIFY(old.model_key.empty());
    QVERIFY(std::isnan(old.gaps_pct));
    QVERIFY(!old.soft_iron_heading_only);
    QCOMPARE(lodestone::record_calibration(old).model, lodestone::CalibrationModel::Sphere);
    // The first calibration write adds the table; the old row keeps working.
    CalibrationRecord rec = softIronRecord("new");
    file.save_calibration(rec);
    p = file.load();
    QCOMPARE(p.calibrations.size(), std::size_t(2));
    QVERIFY(p.calibrations[0].model_key.empty());
    compareRecords(p.calibrations[1], rec);
  }

  void settingsKeepARecordPerSensor() {
    QSettings().clear();
    const CalibrationRecord a = softIronRecord("serial:/dev/ttyACM0");
    CalibrationRecord b = softIronRecord("ble:AA:BB/mag");
    b.offset = lodestone::Vec3(3.67, 0.16, 4.52);
    b.model = "hard-iron";
    b.soft_iron_heading_only = false;
    CalibrationStore::writeSettings(a);
    CalibrationStore::writeSettings(b);
    compareRecords(*CalibrationStore::fromSettings(QStringLiteral("serial:/dev/ttyACM0")), a);
    compareRecords(*CalibrationStore::fromSettings(QStringLiteral("ble:AA:BB/mag")), b);
    QVERIFY(!CalibrationStore::fromSettings(QStringLiteral("serial:/dev/ttyACM1")).has_value());
    // A damaged entry is no calibration rather than a wrong one.
    {
      QSettings s;
      s.setValue(QStringLiteral("calibrations/broken/offset"), QStringLiteral("1,2"));
    }
    QVERIFY(!CalibrationStore::fromSettings(QStringLiteral("broken")).has_value());
  }

  void hardIronOnEverySampleSoftIronOnlyForHeading() {
    lodestone::Walk walk = calib_test::rotationWalk();
    walk.samples.resize(20);
    SourceManager sources;
    sources.setSource(std::make_unique<lodestone::sensors::ReplaySource>(walk));
    auto* replay = static_cast<lodestone::sensors::ReplaySource*>(sources.source());
    replay->setSpeed(0.0);
    CalibrationRecord rec = softIronRecord(sources.sourceId().toStdString());
    sources.setCalibration(rec);
    QVERIFY(sources.headingUsesSoftIron());
    QSignalSpy corrected(&sources, &SourceManager::sampleReceived);
    QSignalSpy heading(&sources, &SourceManager::headingSampleReceived);
    QSignalSpy finished(replay, &lodestone::sensors::ReplaySource::finished);
    sources.start();
    QVERIFY(finished.wait(10000));
    QCOMPARE(corrected.count(), 20);
    const lodestone::Calibration cal = lodestone::record_calibration(rec);
    for (int i = 0; i < 20; ++i) {
      const lodestone::Vec3 raw = walk.samples[static_cast<std::size_t>(i)].mag;
      QVERIFY((corrected.at(i).at(0).value<lodestone::RawSample>().mag - (raw - rec.offset)).norm() < 1e-12);
      QVERIFY((heading.at(i).at(0).value<lodestone::RawSample>().mag - cal.matrix * (raw - rec.offset)).norm() < 1e-12);
    }
    // Without the user's consent the heading stream is hard iron only too.
    rec.soft_iron_heading_only = false;
    sources.setCalibration(rec);
    QVERIFY(!sources.headingUsesSoftIron());
    // A record that cannot be used leaves the sensor uncalibrated, with a message.
    QSignalSpy errors(&sources, &SourceManager::errorOccurred);
    rec.model = "mystery";
    sources.setCalibration(rec);
    QVERIFY(!sources.isCalibrated());
    QCOMPARE(errors.count(), 1);
  }
};

QTEST_MAIN(TestCalibrationStorage)
#include "test_calibration_storage.moc"
