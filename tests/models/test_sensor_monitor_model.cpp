// SensorMonitorModel and SensorStatisticsModel: the ring, the coalesced <= 25 Hz refresh, min/max
// decimation that keeps spikes, a restarted device clock, and the statistics rows by reason.
#include <QAbstractItemModelTester>
#include <QElapsedTimer>
#include <QSignalSpy>
#include <QTest>

#include "sensor_monitor_model.h"
#include "sensor_statistics_model.h"
#include "simulated_source.h"
#include "source_manager.h"

using lodestone::RawSample;
using lodestone::Vec3;
using lodestone::models::SensorMonitorModel;
using lodestone::models::SensorStatisticsModel;
using lodestone::models::SourceManager;
using lodestone::sensors::SampleSource;

namespace {

// A source the test feeds by hand, with parser statistics it can set.
class FakeSource : public SampleSource {
 public:
  QString id() const override { return QStringLiteral("fake:1"); }
  void start() override { setState(State::Streaming); }
  void stop() override { setState(State::Disconnected); }
  void feed(double t, const Vec3& m) {
    RawSample s;
    s.t = t;
    s.mag = m;
    emit sampleReceived(s);
  }
  lodestone::sensors::SourceStatistics statistics() const override {
    auto s = SampleSource::statistics();
    s.parse = parse;
    s.protocol = QStringLiteral("motioncal");
    return s;
  }
  lodestone::ParseStats parse;
};

FakeSource* install(SourceManager& m) {
  auto f = std::make_unique<FakeSource>();
  auto* raw = f.get();
  m.setSource(std::move(f));
  m.start();
  return raw;
}

}  // namespace

class TestSensorMonitorModel : public QObject {
  Q_OBJECT

 private slots:
  void aBurstIsOneRefreshWithEverySampleKept() {
    SourceManager m;
    SensorMonitorModel mon(&m);
    FakeSource* src = install(m);
    QSignalSpy refreshed(&mon, &SensorMonitorModel::refreshed);
    for (int i = 0; i < 300; ++i) src->feed(i * 0.005, Vec3(10.0 + i * 0.01, -3.0, -40.0));
    QCOMPARE(refreshed.count(), 0);  // nothing redrawn per sample
    QVERIFY(refreshed.wait(500));
    QCOMPARE(refreshed.count(), 1);
    QCOMPARE(mon.samplesConsumed(), quint64(300));
    QCOMPARE(mon.ring().size(), size_t(300));
    QCOMPARE(mon.series(SensorMonitorModel::SeriesX).size(), 300);  // under the point budget: all
    const QPointF last = mon.series(SensorMonitorModel::SeriesF).back();
    QCOMPARE(last.x(), 299 * 0.005);
    QVERIFY(qAbs(last.y() - Vec3(12.99, -3.0, -40.0).norm()) < 1e-9);
    QVERIFY(qAbs(mon.current()[0] - 12.99) < 1e-9);
    QCOMPARE(mon.scatter().size(), 300);
    // Axes: time from 0 over the window; every value inside its range.
    QCOMPARE(mon.timeRange().lo, 0.0);
    QCOMPARE(mon.timeRange().hi, mon.windowSeconds());
    QVERIFY(mon.componentRange().lo <= -40.0 && mon.componentRange().hi >= 12.99);
    QVERIFY(mon.fieldRange().lo <= 41.0 && mon.fieldRange().hi >= 42.1);
    const auto xr = mon.scatterXRange(), yr = mon.scatterYRange();
    QVERIFY(qAbs((xr.hi - xr.lo) - (yr.hi - yr.lo)) < 1e-9);  // square, so circles stay round
    QVERIFY(xr.lo <= 10.0 && xr.hi >= 12.99 && yr.lo <= -3.0 && yr.hi >= -3.0);
  }

  void decimationKeepsTheSpikeAndTheBudget() {
    SourceManager m;
    SensorMonitorModel mon(&m);
    mon.setMaxPointsPerSeries(200);
    FakeSource* src = install(m);
    QSignalSpy refreshed(&mon, &SensorMonitorModel::refreshed);
    for (int i = 0; i < 2000; ++i)  // 10 s at 200 Hz, a one-sample spike of +50 uT on Y'
      src->feed(i * 0.005, Vec3(5.0, i == 1234 ? 52.0 : 2.0, -30.0));
    QVERIFY(refreshed.wait(500));
    const auto& y = mon.series(SensorMonitorModel::SeriesY);
    QVERIFY2(y.size() <= 200, qPrintable(QString::number(y.size())));
    QVERIFY(y.size() >= 100);
    bool spike = false;
    for (const QPointF& p : y) spike = spike || p.y() == 52.0;
    QVERIFY(spike);
    for (int i = 1; i < y.size(); ++i) QVERIFY(y[i].x() >= y[i - 1].x());  // in time order
    QVERIFY(mon.scatter().size() <= 200);
    // A 10 s window at 200 Hz with 2000 samples: the window starts at t_end - 10 s.
    mon.setWindowSeconds(2.0);
    mon.refreshNow();
    QVERIFY(mon.series(SensorMonitorModel::SeriesX).front().x() >= 1999 * 0.005 - 2.0 - 1e-9);
  }

  void aRestartedClockStartsANewTimeBase() {
    SourceManager m;
    SensorMonitorModel mon(&m);
    FakeSource* src = install(m);
    for (int i = 0; i < 50; ++i) src->feed(100.0 + i * 0.1, Vec3(1, 2, 3));
    src->feed(0.0, Vec3(4, 5, 6));  // the device reset (a replay from its start)
    mon.refreshNow();
    QCOMPARE(mon.ring().size(), size_t(1));
    QCOMPARE(mon.series(SensorMonitorModel::SeriesX).size(), 1);
    QCOMPARE(mon.currentTime(), 0.0);
    QCOMPARE(mon.samplesConsumed(), quint64(51));
    m.setSource(nullptr);  // no source: empty, counters reset
    QVERIFY(!mon.hasSample());
    QCOMPARE(mon.samplesConsumed(), quint64(0));
  }

  void refreshesAtMost25TimesASecondUnderA200HzStream() {
    SourceManager m;
    SensorMonitorModel mon(&m);
    FakeSource* src = install(m);
    QSignalSpy refreshed(&mon, &SensorMonitorModel::refreshed);
    QElapsedTimer clock;
    clock.start();
    int n = 0;
    while (clock.elapsed() < 1000) {  // 200 Hz in real time, one sample per 5 ms
      src->feed(n * 0.005, Vec3(1, 2, 3));
      ++n;
      QTest::qWait(5);
    }
    const double hz = refreshed.count() * 1000.0 / static_cast<double>(clock.elapsed());
    QVERIFY2(hz <= 26.0, qPrintable(QString::number(hz)));
    QVERIFY2(hz >= 5.0, qPrintable(QString::number(hz)));  // and it did refresh while streaming
    QCOMPARE(mon.samplesConsumed(), quint64(n));
  }

  void statisticsShowStateAndParseErrorsByReason() {
    SourceManager m;
    SensorMonitorModel mon(&m);
    SensorStatisticsModel stats(&mon);
    QAbstractItemModelTester tester(&stats, QAbstractItemModelTester::FailureReportingMode::QtTest);
    QCOMPARE(stats.columnCount(), 2);
    QCOMPARE(stats.value(QStringLiteral("State")), QStringLiteral("No sensor"));
    FakeSource* src = install(m);
    src->parse.reject(lodestone::RejectReason::Checksum, 4);
    src->parse.reject(lodestone::RejectReason::NonTextLine, 2);
    for (int i = 0; i < 20; ++i) src->feed(i * 0.1, Vec3(1, 2, 3));
    stats.update();
    QCOMPARE(stats.value(QStringLiteral("State")), SampleSource::stateName(SampleSource::State::Streaming));
    QCOMPARE(stats.value(QStringLiteral("Source")), QStringLiteral("fake:1"));
    QCOMPARE(stats.value(QStringLiteral("Protocol")), QStringLiteral("motioncal"));
    QCOMPARE(stats.value(QStringLiteral("Samples")), QStringLiteral("20"));
    QCOMPARE(stats.value(QStringLiteral("Parse errors")), QStringLiteral("6"));
    QCOMPARE(stats.value(QStringLiteral("  checksum")), QStringLiteral("4"));
    QCOMPARE(stats.value(QStringLiteral("  non text line")), QStringLiteral("2"));
    QCOMPARE(stats.value(QStringLiteral("  bad number")), QString());  // only reasons seen
    QCOMPARE(stats.parseErrors(), quint64(6));
    const int row = [&] {
      for (int r = 0; r < stats.rowCount(); ++r)
        if (stats.index(r, 0).data().toString() == QStringLiteral("Parse errors")) return r;
      return -1;
    }();
    QVERIFY(row >= 0);
    QVERIFY(stats.index(row, 1).data(Qt::ForegroundRole).isValid());  // shown as a problem
  }

  void followsTheSimulatorInRealTime() {
    SourceManager m;
    SensorMonitorModel mon(&m);
    lodestone::sensors::SimulationParams p;
    p.rate_hz = 100.0;
    m.setSource(std::make_unique<lodestone::sensors::SimulatedSource>(p));
    m.start();
    QTRY_VERIFY_WITH_TIMEOUT(mon.series(SensorMonitorModel::SeriesF).size() >= 20, 3000);
    QVERIFY(mon.statistics().samples >= 20);
    QVERIFY(mon.refreshCount() >= 1);
    QVERIFY(mon.current()[3] > 20.0 && mon.current()[3] < 100.0);  // F of the demo house, in uT
  }
};

QTEST_MAIN(TestSensorMonitorModel)
#include "test_sensor_monitor_model.moc"
