// SimulatedSource and ReplaySource (lodestone_sensors; here until tests/sensors is wired up):
// the simulated sensor reads the demo building's field with the stated noise, walks its path,
// streams on its timer; replay emits the recorded samples in order and respects its speed.
#include <cmath>

#include <QElapsedTimer>
#include <QSignalSpy>
#include <QThread>
#include <QtTest>

#include "demo_fixture.h"
#include "replay_source.h"
#include "simulated_source.h"

using lodestone::RawSample;
using lodestone::sensors::ReplaySource;
using lodestone::sensors::SampleSource;
using lodestone::sensors::SimulatedSource;

class TestSampleSources : public QObject {
  Q_OBJECT

 private slots:
  void simulatedNoiseAndGravity() {
    SimulatedSource src;
    const lodestone::Point2 p{3.5, 2.5};
    src.setPosition(p);
    src.setHeading(0.3);
    std::vector<RawSample> got;
    connect(&src, &SampleSource::sampleReceived, this, [&](const RawSample& s) { got.push_back(s); });
    constexpr int kN = 4000;
    for (int i = 0; i < kN; ++i) src.tick();
    QCOMPARE(static_cast<int>(got.size()), kN);
    QCOMPARE(got[10].t, 1.0);  // 10 Hz
    lodestone::Vec3 mean = lodestone::Vec3::Zero(), accel = lodestone::Vec3::Zero();
    double meanF = 0;
    for (const auto& s : got) {
      mean += s.mag;
      accel += *s.accel;
      meanF += s.components()[static_cast<int>(lodestone::Component::F)];
    }
    mean /= kN;
    accel /= kN;
    meanF /= kN;
    double var = 0;
    for (const auto& s : got) var += (s.mag - mean).squaredNorm() / 3.0;
    const double sd = std::sqrt(var / (kN - 1));
    QVERIFY2(std::abs(sd - 0.5) < 0.03, qPrintable(QString::number(sd)));  // Table III noise
    QVERIFY((accel - lodestone::Vec3(0, 0, 9.81)).norm() < 0.01);
    // The level device at heading h reads the world field rotated about the vertical.
    const lodestone::Vec3 w = lodestone::DemoField(1).field_at(p);
    const double h = 0.3;
    const lodestone::Vec3 want(w.x() * std::sin(h) - w.y() * std::cos(h), w.x() * std::cos(h) + w.y() * std::sin(h), w.z());
    QVERIFY2((mean - want).norm() < 0.05, qPrintable(QString::number((mean - want).norm())));
    QVERIFY(std::abs(meanF - w.norm()) < 0.05);
  }

  void simulatedAgreesWithTheDemoSurvey() {
    // Same field seed as make_demo_project(): a reading in a surveyed cell matches its fingerprint.
    const auto& fp = lodestone::testing::demoProject().sites[0].fingerprints[57];
    SimulatedSource src;
    src.setPosition(fp.position);
    double f = 0;
    connect(&src, &SampleSource::sampleReceived, this,
            [&](const RawSample& s) { f += s.components()[static_cast<int>(lodestone::Component::F)]; });
    for (int i = 0; i < 400; ++i) src.tick();
    QVERIFY(std::abs(f / 400 - fp.mean[static_cast<int>(lodestone::Component::F)]) < 0.2);
  }

  void deterministicFromSeed() {
    SimulatedSource a, b;
    RawSample sa, sb;
    connect(&a, &SampleSource::sampleReceived, this, [&](const RawSample& s) { sa = s; });
    connect(&b, &SampleSource::sampleReceived, this, [&](const RawSample& s) { sb = s; });
    for (int i = 0; i < 5; ++i) {
      a.tick();
      b.tick();
    }
    QCOMPARE(sa.mag, sb.mag);
    QCOMPARE(*sa.accel, *sb.accel);
  }

  void walksItsPath() {
    SimulatedSource src;
    QSignalSpy finished(&src, &SimulatedSource::pathFinished);
    src.setPath({{0.5, 0.5}, {2.5, 0.5}, {2.5, 1.5}}, 1.0);  // 3 m at 1 m/s, 10 Hz
    QVERIFY(src.walking());
    for (int i = 0; i < 15; ++i) src.tick();
    QVERIFY(std::abs(src.position().x - 2.0) < 1e-9);
    for (int i = 0; i < 20; ++i) src.tick();
    QCOMPARE(finished.count(), 1);
    QVERIFY(!src.walking());
    QVERIFY(std::abs(src.position().x - 2.5) < 1e-9 && std::abs(src.position().y - 1.5) < 1e-9);
    QSignalSpy errors(&src, &SampleSource::errorOccurred);
    src.setPath({}, 1.0);
    QCOMPARE(errors.count(), 1);
  }

  void streamsOnItsTimer() {
    SimulatedSource src;
    src.setRate(50.0);
    QSignalSpy states(&src, &SampleSource::stateChanged);
    QSignalSpy samples(&src, &SampleSource::sampleReceived);
    src.start();
    QCOMPARE(src.state(), SampleSource::State::Streaming);
    QTRY_VERIFY_WITH_TIMEOUT(samples.count() >= 5, 5000);
    src.stop();
    QCOMPARE(src.state(), SampleSource::State::Disconnected);
    QCOMPARE(states.count(), 3);  // Connecting, Streaming, Disconnected
    QVERIFY(QMetaType::fromName("lodestone::RawSample").isValid());
    QVERIFY(QVariant::fromValue(RawSample{}).isValid());
  }

  void simulatorCatchesUpAfterAStall() {
    // A busy GUI thread must not lower the simulated rate: the owed samples arrive in a burst.
    lodestone::sensors::SimulationParams p;
    p.rate_hz = 200.0;
    SimulatedSource sim(p);
    QSignalSpy spy(&sim, &SampleSource::sampleReceived);
    QElapsedTimer clock;
    clock.start();
    sim.start();
    QTest::qWait(200);
    QThread::msleep(300);  // the event loop is blocked: no timer fires
    QTest::qWait(500);
    sim.stop();
    const double expected = static_cast<double>(clock.elapsed()) * 0.2;
    QVERIFY2(spy.count() > 0.85 * expected && spy.count() <= expected + 2,
             qPrintable(QStringLiteral("%1 samples in %2 ms").arg(spy.count()).arg(clock.elapsed())));
  }

  void replayEmitsTheWalkInOrder() {
    const lodestone::Walk& walk = lodestone::testing::demoProject().sites[0].walks.at(0);
    ReplaySource src(walk);
    src.setSpeed(0.0);  // as fast as possible
    std::vector<double> times;
    connect(&src, &SampleSource::sampleReceived, this, [&](const RawSample& s) { times.push_back(s.t); });
    QSignalSpy finished(&src, &ReplaySource::finished);
    src.start();
    QVERIFY(finished.wait(10000));
    QCOMPARE(times.size(), walk.samples.size());
    for (size_t i = 0; i < times.size(); ++i) QCOMPARE(times[i], walk.samples[i].t);
    QCOMPARE(src.state(), SampleSource::State::Disconnected);
  }

  void replayRespectsSpeed() {
    const lodestone::Walk& walk = lodestone::testing::demoProject().sites[0].walks.at(0);
    ReplaySource src(walk);
    const double speed = 100.0;
    src.setSpeed(speed);
    QSignalSpy finished(&src, &ReplaySource::finished);
    QElapsedTimer clock;
    clock.start();
    src.start();
    QVERIFY(finished.wait(30000));
    // It can be late under load, but never early: the samples are paced by their timestamps.
    QVERIFY(clock.elapsed() >= 1000.0 * walk.duration() / speed * 0.95);
  }

  void emptyWalkIsAnError() {
    ReplaySource src(lodestone::Walk{});
    QSignalSpy errors(&src, &SampleSource::errorOccurred);
    src.start();
    QCOMPARE(errors.count(), 1);
    QCOMPARE(src.state(), SampleSource::State::Error);
  }
};

QTEST_GUILESS_MAIN(TestSampleSources)
#include "test_sample_sources.moc"
