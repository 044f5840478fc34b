// SourceManager: forwards samples and state of the source it owns, counts them, measures the rate,
// and replaces or clears its source without leaking signals from the old one.
#include <QPointer>
#include <QSignalSpy>
#include <QTest>

#include "simulated_source.h"
#include "source_manager.h"

using lodestone::models::SourceManager;
using lodestone::sensors::SampleSource;
using lodestone::sensors::SimulatedSource;

class TestSourceManager : public QObject {
  Q_OBJECT

 private slots:
  void forwardsSamplesAndState() {
    SourceManager m;
    QCOMPARE(m.state(), SampleSource::State::Disconnected);
    QVERIFY(m.sourceId().isEmpty());
    auto sim = std::make_unique<SimulatedSource>();
    auto* raw = sim.get();
    QSignalSpy changed(&m, &SourceManager::sourceChanged);
    m.setSource(std::move(sim));
    QCOMPARE(changed.count(), 1);
    QCOMPARE(m.source(), raw);
    QSignalSpy samples(&m, &SourceManager::sampleReceived);
    QSignalSpy states(&m, &SourceManager::stateChanged);
    m.start();
    QCOMPARE(m.state(), SampleSource::State::Streaming);
    QVERIFY(states.count() >= 1);
    for (int i = 0; i < 5; ++i) raw->tick();
    QCOMPARE(samples.count(), 5);
    QCOMPARE(m.samplesReceived(), quint64(5));
    QVERIFY(m.lastSample() != nullptr);
    QVERIFY(m.lastSampleAge() >= 0.0);
  }

  void measuresTheRateOfARealTimeStream() {
    SourceManager m;
    lodestone::sensors::SimulationParams p;
    p.rate_hz = 50.0;
    m.setSource(std::make_unique<SimulatedSource>(p));
    m.start();
    QTest::qWait(1200);
    const double rate = m.rateHz();
    QVERIFY2(rate > 30.0 && rate < 70.0, qPrintable(QString::number(rate)));
  }

  void replacingTheSourceDropsTheOldOne() {
    SourceManager m;
    auto first = std::make_unique<SimulatedSource>();
    QPointer<SimulatedSource> old = first.get();
    m.setSource(std::move(first));
    m.start();
    m.setSource(std::make_unique<SimulatedSource>());
    QVERIFY(old.isNull());  // deleted, so it can emit nothing more
    QCOMPARE(m.samplesReceived(), quint64(0));
    m.setSource(nullptr);
    QVERIFY(!m.hasSource());
    QCOMPARE(m.rateHz(), 0.0);
  }
};

QTEST_GUILESS_MAIN(TestSourceManager)
#include "test_source_manager.moc"
