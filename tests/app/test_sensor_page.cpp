// The Sensor page offscreen: connect the simulator through its URI, see the charts fill and the
// statistics move, run a static test and check its numbers against the simulator's 0.5 uT noise,
// save and reload it as a reference, watch for interference, show clear errors for bad sources,
// keep up with a 200 Hz stream (measured: samples consumed, event-loop latency, chart refresh
// rate), and save screenshots of the page for review.
#include <algorithm>
#include <cmath>
#include <ctime>

#include <QDir>
#include <QElapsedTimer>
#include <QSignalSpy>
#include <QTableView>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>

#include "diagnostics_interference_model.h"
#include "diagnostics_static_test_model.h"
#include "sensor_connect_panel.h"
#include "sensor_diagnostics_panel.h"
#include "sensor_live_view.h"
#include "sensor_monitor_model.h"
#include "sensor_page.h"
#include "sensor_statistics_model.h"
#include "source_manager.h"

using lodestone::Component;
using lodestone::app::SensorConnectPanel;
using lodestone::app::SensorPage;
using lodestone::models::DiagnosticsStaticTestModel;
using lodestone::models::SensorMonitorModel;
using lodestone::models::SourceManager;
using lodestone::sensors::SampleSource;
namespace diag = lodestone::diagnostics;

namespace {

void saveScreenshot(QWidget* w, const QString& name) {
  QDir().mkpath(QStringLiteral(LODESTONE_SCREENSHOT_DIR));
  const QString path = QDir(QStringLiteral(LODESTONE_SCREENSHOT_DIR)).filePath(name);
  QVERIFY2(w->grab().save(path), qPrintable(path));
}

// A 200 Hz device as a serial port delivers it: samples are due by the wall clock, and every tick
// emits all samples due since the last one, so a GUI thread that was busy gets a burst (a backlog),
// never fewer samples. The stream is a slow rotation so the charts and the scatter show a shape.
class ClockedSource : public SampleSource {
 public:
  explicit ClockedSource(double hz) : hz_(hz) {
    timer_.setTimerType(Qt::PreciseTimer);
    timer_.setInterval(5);
    QObject::connect(&timer_, &QTimer::timeout, this, [this] { pump(); });
  }
  QString id() const override { return QStringLiteral("test:clocked-200Hz"); }
  void start() override {
    clock_.start();
    timer_.start();
    setState(State::Streaming);
  }
  void stop() override {
    timer_.stop();
    setState(State::Disconnected);
  }
  quint64 emitted() const { return n_; }
  quint64 largestBurst() const { return burst_; }
  void resetBurst() { burst_ = 0; }

 private:
  void pump() {
    const auto due = static_cast<quint64>(static_cast<double>(clock_.nsecsElapsed()) * 1e-9 * hz_);
    if (due > n_) burst_ = std::max(burst_, due - n_);
    for (; n_ < due; ++n_) {
      lodestone::RawSample s;
      s.t = static_cast<double>(n_) / hz_;
      const double a = 0.5 * s.t;  // a turn every 12.6 s
      s.mag = lodestone::Vec3(20.0 * std::cos(a), 20.0 * std::sin(a), -44.0);
      emit sampleReceived(s);
    }
  }
  double hz_;
  QTimer timer_;
  QElapsedTimer clock_;
  quint64 n_ = 0;
  quint64 burst_ = 0;
};

struct Page {
  SourceManager sources;
  SensorPage page{&sources};
  Page() {
    page.resize(1400, 900);
    page.show();
  }
};

}  // namespace

class TestSensorPage : public QObject {
  Q_OBJECT

 private slots:
  void connectsTheSimulatorAndRunsAStaticTest() {
    Page p;
    QVERIFY(QTest::qWaitForWindowExposed(&p.page));
    QVERIFY(p.page.stateText().contains(QStringLiteral("No sensor")));
    p.page.connectPanel()->setSimulatorRate(200.0);
    QCOMPARE(p.page.connectPanel()->sourceUri(), QStringLiteral("sim:demo?rate=200&noise=0.5"));
    QString error;
    QVERIFY2(p.page.connectUri(p.page.connectPanel()->sourceUri(), &error), qPrintable(error));
    QCOMPARE(p.sources.state(), SampleSource::State::Streaming);
    QVERIFY2(p.page.stateText().contains(QStringLiteral("Streaming")), qPrintable(p.page.stateText()));

    // The charts fill and the statistics move.
    QTRY_VERIFY_WITH_TIMEOUT(p.page.liveView()->seriesPointCount(SensorMonitorModel::SeriesF) >= 50, 3000);
    QVERIFY(p.page.liveView()->seriesPointCount(SensorMonitorModel::SeriesX) >= 50);
    QVERIFY(p.page.liveView()->scatterPointCount() >= 50);
    QVERIFY(p.page.liveView()->currentText(3) != QStringLiteral("\u2014"));
    const quint64 before = p.page.statistics()->value(QStringLiteral("Samples")).toULongLong();
    QTest::qWait(400);
    const quint64 after = p.page.statistics()->value(QStringLiteral("Samples")).toULongLong();
    QVERIFY2(after > before, qPrintable(QStringLiteral("%1 -> %2").arg(before).arg(after)));
    QVERIFY(p.page.statistics()->value(QStringLiteral("Rate (Hz)")).toDouble() > 50.0);

    // A static test of 200 samples (the paper's Table V count) on the still simulator.
    DiagnosticsStaticTestModel* st = p.page.staticTest();
    QSignalSpy finished(st, &DiagnosticsStaticTestModel::finished);
    p.page.diagnostics()->setStaticSamples(200);
    QVERIFY(p.page.diagnostics()->startStaticTest());
    QVERIFY(finished.wait(10000));
    const diag::StaticTestResult& r = st->result();
    QCOMPARE(r.samples, quint64(200));
    for (Component c : {Component::Xs, Component::Ys, Component::Zs}) {
      // sd of 200 draws of 0.5 uT noise: 0.5 +- 0.025 (one standard error); allow four.
      QVERIFY2(std::abs(r[c].sd_ut - 0.5) < 0.1, qPrintable(QString::number(r[c].sd_ut)));
    }
    const double fOfMean = lodestone::Vec3(r[Component::Xs].mean_ut, r[Component::Ys].mean_ut,
                                           r[Component::Zs].mean_ut).norm();
    QVERIFY(std::abs(r[Component::F].mean_ut - fOfMean) < 0.05);  // still sensor: F of the mean field
    QVERIFY(r[Component::F].mean_ut > 20.0 && r[Component::F].mean_ut < 100.0);
    QVERIFY(r.rate_hz() > 150.0 && r.rate_hz() < 250.0);  // sample times of a 200 Hz device
    // The table shows those numbers.
    auto* table = p.page.findChild<QTableView*>(QStringLiteral("staticTable"));
    QVERIFY(table);
    QCOMPARE(table->model()->index(3, DiagnosticsStaticTestModel::MeanCol).data().toString(),
             QString::number(r[Component::F].mean_ut, 'f', 2));
    QVERIFY(p.page.diagnostics()->message().contains(QStringLiteral("200 samples")));

    // Saved, then loaded back as the reference: a second run compares against it (Table V).
    QTemporaryDir dir;
    const QString file = dir.filePath(QStringLiteral("desk.json"));
    QVERIFY(p.page.diagnostics()->saveStaticResult(file));
    QVERIFY(p.page.diagnostics()->loadStaticReference(file));
    QVERIFY(!table->isColumnHidden(DiagnosticsStaticTestModel::MeanRatioCol));
    QVERIFY(p.page.diagnostics()->startStaticTest());
    QVERIFY(finished.wait(10000));
    for (int row = 0; row < 4; ++row) {  // same still sensor: the means agree within a percent
      const double pct = table->model()->index(row, DiagnosticsStaticTestModel::MeanRatioCol).data().toString().toDouble();
      const double mean = std::abs(st->result()[st->rowComponents()[row]].mean_ut);
      if (mean > 5.0) QVERIFY2(std::abs(pct - 100.0) < 1.0, qPrintable(QString::number(pct)));
    }
    saveScreenshot(&p.page, QStringLiteral("sensor-page.png"));

    // Interference: with nothing moving, the baseline is followed by a clear field.
    QVERIFY(p.page.diagnostics()->startInterferenceTest());
    QTRY_COMPARE_WITH_TIMEOUT(p.page.interference()->phase(), diag::InterferencePhase::Clear, 3000);
    QTest::qWait(300);
    QCOMPARE(p.page.interference()->rowCount(), 0);
    QVERIFY(p.page.interference()->report()->max_deviation_ut < 2.0);

    p.page.disconnectSource();
    QVERIFY(!p.sources.hasSource());
    QVERIFY(p.page.stateText().contains(QStringLiteral("No sensor")));
  }

  void badSourcesGiveClearMessages() {
    Page p;
    QString error;
    QVERIFY(!p.page.connectUri(QStringLiteral("bogus:thing"), &error));
    QVERIFY2(p.page.messageText().contains(QStringLiteral("bogus:thing")), qPrintable(p.page.messageText()));
    QVERIFY(!error.isEmpty());
    QVERIFY(!p.sources.hasSource());
    QVERIFY(!p.page.connectUri(QStringLiteral("replay:/no/such/walk.csv"), &error));
    QVERIFY(p.page.messageText().contains(QStringLiteral("/no/such/walk.csv")));
    // A serial path that does not exist opens (the port is tried at start) and then fails, visibly.
    p.page.connectPanel()->setSerialPath(QStringLiteral("/dev/lodestone-no-such-tty"));
    QVERIFY(p.page.connectPanel()->sourceUri().startsWith(QStringLiteral("serial:/dev/lodestone-no-such-tty?baud=115200")));
    p.page.connectUri(p.page.connectPanel()->sourceUri());
    QTRY_COMPARE_WITH_TIMEOUT(p.sources.state(), SampleSource::State::Error, 3000);
    QVERIFY2(p.page.stateText().contains(QStringLiteral("Error")), qPrintable(p.page.stateText()));
    QVERIFY2(p.page.messageText().contains(QStringLiteral("/dev/lodestone-no-such-tty")), qPrintable(p.page.messageText()));
    // The tests refuse to run without a stream, and say why.
    QVERIFY(!p.page.diagnostics()->startStaticTest());
    QVERIFY(p.page.diagnostics()->message().contains(QStringLiteral("Connect a sensor")));
    saveScreenshot(&p.page, QStringLiteral("sensor-page-error.png"));
  }

  void keepsUpWithA200HzStream() {
    Page p;
    QVERIFY(QTest::qWaitForWindowExposed(&p.page));
    auto owned = std::make_unique<ClockedSource>(200.0);
    ClockedSource* src = owned.get();
    p.sources.setSource(std::move(owned));
    p.sources.start();
    // An event-loop probe: a 10 ms timer whose lateness is how long the GUI thread was busy.
    QElapsedTimer clock;
    double worstLateMs = 0.0, lastMs = 0.0;
    QTimer probe;
    probe.setTimerType(Qt::PreciseTimer);
    probe.setInterval(10);
    QObject::connect(&probe, &QTimer::timeout, [&] {
      const double now = static_cast<double>(clock.nsecsElapsed()) * 1e-6;
      worstLateMs = std::max(worstLateMs, now - lastMs - 10.0);
      lastMs = now;
    });
    QTest::qWait(300);  // settle: the first chart layouts are dearer
    const quint64 consumed0 = p.page.monitor()->samplesConsumed();
    const quint64 emitted0 = src->emitted();
    const quint64 redraws0 = p.page.liveView()->redraws();
    src->resetBurst();
    const std::clock_t cpu0 = std::clock();
    clock.start();
    probe.start();
    const int seconds = 3;
    QTest::qWait(seconds * 1000);
    probe.stop();
    const double elapsed = static_cast<double>(clock.nsecsElapsed()) * 1e-9;
    const double cpu = static_cast<double>(std::clock() - cpu0) / CLOCKS_PER_SEC;
    const double consumed = static_cast<double>(p.page.monitor()->samplesConsumed() - consumed0);
    const double emitted = static_cast<double>(src->emitted() - emitted0);
    const double redrawHz = static_cast<double>(p.page.liveView()->redraws() - redraws0) / elapsed;
    qInfo("200 Hz stream for %.2f s: %.0f samples emitted (%.1f Hz), %.0f consumed, largest backlog %llu samples "
          "(%.0f ms), chart refresh %.1f Hz, worst event-loop lateness %.1f ms, CPU %.0f %% of one core",
          elapsed, emitted, emitted / elapsed, consumed, static_cast<unsigned long long>(src->largestBurst()),
          static_cast<double>(src->largestBurst()) * 5.0, redrawHz, worstLateMs, 100.0 * cpu / elapsed);
    QCOMPARE(consumed, emitted);  // every sample reached the live view, none was dropped
    // Emitted by the wall clock, so a GUI that fell behind shows up as a backlog, not a lower rate.
    QVERIFY2(emitted / elapsed > 190.0, qPrintable(QString::number(emitted / elapsed)));
    QVERIFY2(redrawHz <= 27.0 && redrawHz >= 5.0, qPrintable(QString::number(redrawHz)));
    // Generous bounds: CI machines are shared; a GUI that cannot keep up grows without bound.
    QVERIFY2(worstLateMs < 500.0, qPrintable(QString::number(worstLateMs)));
    QVERIFY2(src->largestBurst() < 100, qPrintable(QString::number(src->largestBurst())));
    QVERIFY(p.page.monitor()->series(SensorMonitorModel::SeriesF).size() <= p.page.monitor()->maxPointsPerSeries());
    saveScreenshot(&p.page, QStringLiteral("sensor-page-200hz.png"));
  }
};

QTEST_MAIN(TestSensorPage)
#include "test_sensor_page.moc"
