// The Calibration page offscreen, driven through its buttons by the same replayed rotation as the
// wizard test: Start, Rotate, Review, Save; the page shows what the wizard holds, and screenshots
// of the Rotate and Review steps are written for review.
#include <QDir>
#include <QLabel>
#include <QPushButton>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>

#include "calibration_indicators.h"
#include "calibration_page.h"
#include "calibration_projection_view.h"
#include "calibration_wizard.h"
#include "io/project_file.h"
#include "project_model.h"
#include "replay_source.h"
#include "source_manager.h"
#include "../models/test_calibration_fixture.h"

using lodestone::app::CalibrationPage;
using lodestone::models::CalibrationWizard;
using lodestone::models::SourceManager;
using lodestone::sensors::ReplaySource;
using Step = CalibrationWizard::Step;

namespace {
void shoot(QWidget& w, const QString& name) {
  QTest::qWait(120);  // pending refreshes and layout requests, as a user would see it
  QDir().mkpath(QStringLiteral(LODESTONE_SCREENSHOT_DIR));
  const QString path = QStringLiteral(LODESTONE_SCREENSHOT_DIR "/%1.png").arg(name);
  QVERIFY2(w.grab().save(path), qPrintable(path));
}
}  // namespace

class TestCalibrationPage : public QObject {
  Q_OBJECT

  QTemporaryDir dir_;

 private slots:
  void initTestCase() {
    QVERIFY(dir_.isValid());
    calib_test::useTemporarySettings(dir_);
  }

  void drivesTheWizardThroughItsButtons() {
    const QString path = dir_.filePath(QStringLiteral("page.lodestone"));
    lodestone::save_project(lodestone::Project{}, path.toStdString());
    lodestone::models::ProjectModel project;
    QVERIFY(project.loadFile(path));
    SourceManager sources;
    auto replay = std::make_unique<ReplaySource>(calib_test::rotationWalk());
    replay->setSpeed(0.0);
    ReplaySource* r = replay.get();
    sources.setSource(std::move(replay));

    CalibrationPage page(&project, &sources);
    page.resize(1280, 800);
    page.show();
    QVERIFY(QTest::qWaitForWindowExposed(&page));
    CalibrationWizard* wizard = page.wizard();
    auto* start = page.findChild<QPushButton*>(QStringLiteral("calStart"));
    auto* rotate = page.findChild<QPushButton*>(QStringLiteral("calRotate"));
    auto* review = page.findChild<QPushButton*>(QStringLiteral("calReview"));
    auto* save = page.findChild<QPushButton*>(QStringLiteral("calSave"));
    auto* cancel = page.findChild<QPushButton*>(QStringLiteral("calCancel"));
    QVERIFY(start && rotate && review && save && cancel);
    QVERIFY(start->isEnabled() && !rotate->isEnabled() && !save->isEnabled());

    int seen = 0;
    connect(&sources, &SourceManager::rawSampleReceived, this, [&] {
      if (++seen == calib_test::kStillSamples) {
        QVERIFY(rotate->isEnabled());
        rotate->click();
      }
    });
    QSignalSpy finished(r, &ReplaySource::finished);
    start->click();
    QCOMPARE(wizard->step(), Step::LiveCheck);
    QVERIFY(finished.wait(10000));
    QCOMPARE(wizard->step(), Step::Rotate);
    QTRY_VERIFY(review->isEnabled());  // the page refreshes on a coalescing timer
    auto* hint = page.findChild<QLabel*>(QStringLiteral("calibrationHint"));
    QCOMPARE(hint->text(), wizard->hint());
    auto* xy = page.findChild<lodestone::app::CalibrationProjectionView*>(QStringLiteral("projection0"));
    QTRY_COMPARE(xy->plot().raw.size(), std::size_t(calib_test::kRotationSamples));  // refreshes coalesce
    QVERIFY(xy->plot().before.has_value());  // the live circle
    auto* coverage = page.findChild<lodestone::app::CalibrationCoverageView*>(QStringLiteral("coverageView"));
    QCOMPARE(coverage->coverage().empty(), 0);
    shoot(page, QStringLiteral("calibration-rotate"));

    review->click();
    QCOMPARE(wizard->step(), Step::Review);
    QVERIFY(save->isEnabled());
    const QString text = page.findChild<QLabel*>(QStringLiteral("calibrationReview"))->text();
    QVERIFY2(text.contains(QStringLiteral("Offset")) && text.contains(QStringLiteral("15.0")), qPrintable(text));
    QCOMPARE(xy->plot().corrected.size(), xy->plot().raw.size());
    shoot(page, QStringLiteral("calibration-review"));

    save->click();
    QCOMPARE(wizard->step(), Step::Saved);
    QCOMPARE(project.project().calibrations.size(), std::size_t(1));
    QVERIFY(sources.isCalibrated());
    shoot(page, QStringLiteral("calibration-saved"));
  }
};

QTEST_MAIN(TestCalibrationPage)
#include "test_calibration_page.moc"
