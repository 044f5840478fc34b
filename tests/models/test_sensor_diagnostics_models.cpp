// The diagnostics models on the shared sensor: the static test with known answers, save, load
// and Table V's comparison; the interference test's events as rows; clear errors without a sensor.
#include <cmath>

#include <QAbstractItemModelTester>
#include <QDir>
#include <QFile>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>

#include "diagnostics_interference_model.h"
#include "diagnostics_static_test_model.h"
#include "simulated_source.h"
#include "source_manager.h"

using lodestone::Component;
using lodestone::RawSample;
using lodestone::Vec3;
using lodestone::models::DiagnosticsInterferenceModel;
using lodestone::models::DiagnosticsStaticTestModel;
using lodestone::models::SourceManager;
using lodestone::sensors::SampleSource;
namespace diag = lodestone::diagnostics;

namespace {

class FakeSource : public SampleSource {
 public:
  QString id() const override { return QStringLiteral("fake:diag"); }
  void start() override { setState(State::Streaming); }
  void stop() override { setState(State::Disconnected); }
  void feed(double t, const Vec3& m) {
    RawSample s;
    s.t = t;
    s.mag = m;
    emit sampleReceived(s);
  }
};

FakeSource* install(SourceManager& m) {
  auto f = std::make_unique<FakeSource>();
  auto* raw = f.get();
  m.setSource(std::move(f));
  m.start();
  return raw;
}

double cell(const QAbstractItemModel& model, int row, int col) { return model.index(row, col).data().toString().toDouble(); }

}  // namespace

class TestSensorDiagnosticsModels : public QObject {
  Q_OBJECT

 private slots:
  void staticTestNeedsAStreamingSensor() {
    SourceManager m;
    DiagnosticsStaticTestModel model(&m);
    QString error;
    QVERIFY(!model.start(200, {}, &error));
    QVERIFY(error.contains(QStringLiteral("Connect a sensor")));
    install(m);
    QVERIFY(!model.start(1, {}, &error));
    QVERIFY(error.contains(QStringLiteral("at least 2")));
    QVERIFY(!model.saveResult(QDir::temp().filePath(QStringLiteral("x.json")), &error));
    QVERIFY(error.contains(QStringLiteral("no static test result")));
  }

  void staticTestKnownAnswersSaveLoadAndCompare() {
    SourceManager m;
    DiagnosticsStaticTestModel model(&m);
    QAbstractItemModelTester tester(&model, QAbstractItemModelTester::FailureReportingMode::QtTest);
    FakeSource* src = install(m);
    QSignalSpy finished(&model, &DiagnosticsStaticTestModel::finished);
    QSignalSpy progress(&model, &DiagnosticsStaticTestModel::progressChanged);
    QVERIFY(model.start(4, QStringLiteral("run A")));
    QVERIFY(model.running());
    QCOMPARE(model.rowCount(), 5);  // X', Y', Z', F, H' before the first reading
    // X' = 1, 2, 3, 4: mean 2.5, sd sqrt(5/3); Y' = 10; Z' = -20.
    for (int i = 1; i <= 5; ++i) src->feed(0.1 * i, Vec3(i, 10, -20));  // the 5th is beyond N
    QCOMPARE(finished.count(), 1);
    QVERIFY(!model.running());
    QVERIFY(progress.count() >= 2);
    QCOMPARE(model.done(), 4);
    QCOMPARE(model.rowComponents().front(), Component::Xs);
    QCOMPARE(model.index(0, DiagnosticsStaticTestModel::ComponentCol).data().toString(), QStringLiteral("X'"));
    QCOMPARE(cell(model, 0, DiagnosticsStaticTestModel::MeanCol), 2.5);
    QCOMPARE(cell(model, 0, DiagnosticsStaticTestModel::SdCol), 1.29);  // sqrt(5/3) = 1.291
    QCOMPARE(model.result()[Component::Ys].mean_ut, 10.0);
    QCOMPARE(model.result().source_id, std::string("fake:diag"));
    QCOMPARE(model.result().label, std::string("run A"));
    QVERIFY(model.index(0, DiagnosticsStaticTestModel::RefMeanCol).data().toString().isEmpty());

    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("run-a.json"));
    QVERIFY(model.saveResult(path));
    QVERIFY(QFile::exists(path));

    // Run B reads 4 % higher on X': Table V's delta mu = A / B x 100.
    QVERIFY(model.useResultAsReference());
    QCOMPARE(model.referenceName(), QStringLiteral("run A"));
    QVERIFY(model.start(4, QStringLiteral("run B")));
    for (int i = 1; i <= 4; ++i) src->feed(1.0 + 0.1 * i, Vec3(i * 1.04, 10, -20));
    QCOMPARE(finished.count(), 2);
    QCOMPARE(cell(model, 0, DiagnosticsStaticTestModel::RefMeanCol), 2.5);
    QCOMPARE(cell(model, 0, DiagnosticsStaticTestModel::MeanRatioCol), 96.15);  // 1 / 1.04
    QCOMPARE(cell(model, 0, DiagnosticsStaticTestModel::SdRatioCol), 96.15);
    QCOMPARE(cell(model, 1, DiagnosticsStaticTestModel::MeanRatioCol), 100.0);
    QCOMPARE(cell(model, 0, DiagnosticsStaticTestModel::ShiftCol), 0.1);  // 2.6 - 2.5 uT
    QVERIFY(model.index(0, DiagnosticsStaticTestModel::ShiftCol).data(Qt::ToolTipRole).toString().contains(
        QStringLiteral("standard errors")));
    QVERIFY(model.index(1, DiagnosticsStaticTestModel::SdRatioCol).data().toString() != QStringLiteral("100.00"));

    // The saved run A, loaded back as the reference, gives the same comparison.
    model.clearReference();
    QVERIFY(!model.hasReference());
    QSignalSpy refChanged(&model, &DiagnosticsStaticTestModel::referenceChanged);
    QVERIFY(model.loadReference(path));
    QCOMPARE(refChanged.count(), 1);
    QCOMPARE(model.referenceName(), QStringLiteral("run A"));
    QCOMPARE(cell(model, 0, DiagnosticsStaticTestModel::MeanRatioCol), 96.15);

    // A broken file is refused with its name, and the reference stays.
    const QString bad = dir.filePath(QStringLiteral("bad.json"));
    QFile f(bad);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write("{\"format\": \"something else\"}");
    f.close();
    QString error;
    QVERIFY(!model.loadReference(bad, &error));
    QVERIFY2(error.contains(QStringLiteral("bad.json")), qPrintable(error));
    QVERIFY(model.hasReference());
  }

  void staticTestOfTheSimulatorMeasuresItsNoise() {
    SourceManager m;
    DiagnosticsStaticTestModel model(&m);
    auto sim = std::make_unique<lodestone::sensors::SimulatedSource>();  // noise 0.5 uT, standing still
    auto* raw = sim.get();
    m.setSource(std::move(sim));
    m.start();
    QVERIFY(model.start(2000, {}));
    for (int i = 0; i < 2000; ++i) raw->tick();
    QVERIFY(!model.running());
    for (Component c : {Component::Xs, Component::Ys, Component::Zs})
      QVERIFY2(std::abs(model.result()[c].sd_ut - 0.5) < 0.04, qPrintable(QString::number(model.result()[c].sd_ut)));
  }

  void staticTestStopsWhenTheSensorChanges() {
    SourceManager m;
    DiagnosticsStaticTestModel model(&m);
    install(m);
    QSignalSpy failed(&model, &DiagnosticsStaticTestModel::failed);
    QVERIFY(model.start(100, {}));
    m.setSource(nullptr);
    QCOMPARE(failed.count(), 1);
    QVERIFY(!model.running());
  }

  void interferenceEventsBecomeRows() {
    SourceManager m;
    DiagnosticsInterferenceModel model(&m);
    QAbstractItemModelTester tester(&model, QAbstractItemModelTester::FailureReportingMode::QtTest);
    diag::InterferenceParams p;
    p.baseline_samples = 10;
    p.smoothing_samples = 1;
    p.confirm_samples = 2;
    QString error;
    QVERIFY(!model.start(p, &error));  // no sensor yet
    QVERIFY(error.contains(QStringLiteral("Connect a sensor")));
    FakeSource* src = install(m);
    diag::InterferenceParams wrong = p;
    wrong.hysteresis_ut = 5.0;
    QVERIFY(!model.start(wrong, &error));
    QVERIFY(error.contains(QStringLiteral("hysteresis")));
    QSignalSpy phases(&model, &DiagnosticsInterferenceModel::phaseChanged);
    QVERIFY(model.start(p));
    const Vec3 b(15, 2, -33);
    double t = 0;
    for (int i = 0; i < 10; ++i) src->feed(t += 0.1, b);
    QCOMPARE(model.phase(), diag::InterferencePhase::Clear);
    for (int i = 0; i < 5; ++i) src->feed(t += 0.1, b + Vec3(0, 0, -5));  // an object: 5 uT
    for (int i = 0; i < 5; ++i) src->feed(t += 0.1, b);
    QCOMPARE(model.rowCount(), 1);
    QCOMPARE(model.phase(), diag::InterferencePhase::Clear);
    QCOMPARE(phases.count(), 4);  // started (baseline), clear, interfered, clear
    QCOMPARE(cell(model, 0, DiagnosticsInterferenceModel::StartCol), 0.0);  // first reading after the baseline
    QCOMPARE(cell(model, 0, DiagnosticsInterferenceModel::EndCol), 0.5);
    QCOMPARE(cell(model, 0, DiagnosticsInterferenceModel::PeakCol), 5.0);
    QVERIFY(cell(model, 0, DiagnosticsInterferenceModel::PeakFCol) > 4.0);  // Z' more negative: F grows
    // Table VI: 1.5 cm/s, touching 10 s after the baseline -> 15 cm.
    QCOMPARE(model.rangeCm(1.5, 10.0), 15.0);
    QTemporaryDir dir;
    QVERIFY(model.saveReport(dir.filePath(QStringLiteral("i.json"))));
    QVERIFY(!model.saveReport(dir.filePath(QStringLiteral("missing/i.json")), &error));
    QVERIFY(!error.isEmpty());
    model.stop();
    src->feed(t += 0.1, b + Vec3(0, 0, -50));
    QCOMPARE(model.rowCount(), 1);  // stopped: ignores the sensor
  }
};

QTEST_MAIN(TestSensorDiagnosticsModels)
#include "test_sensor_diagnostics_models.moc"
