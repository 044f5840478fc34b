// LiveLocalizationModel's behaviour: components chosen from what the source gives, the off-map
// warning on a decalibrated sensor, coalesced updates, the known room, the cost at 10^4 cells.
#include <cmath>
#include <numbers>
#include <random>

#include <QElapsedTimer>
#include <QSignalSpy>
#include <QtTest>

#include "demo_fixture.h"
#include "live_localization_model.h"
#include "project_model.h"
#include "replay_source.h"
#include "simulated_source.h"

using namespace lodestone;
using models::LiveLocalizationModel;

class TestLiveLocalizationBehaviour : public QObject {
  Q_OBJECT

 private slots:
  void init() { project_.setProject(testing::demoProject()); }

  void ellipseFromKnownCovariance() {
    // cov = R diag(4, 1) R^T with R a 30 degree rotation: semi-axes 2 and 1 (1 sigma) at 30 degrees.
    const double a = std::numbers::pi / 6, c = std::cos(a), s = std::sin(a);
    const auto e = models::ellipseFromCovariance(4 * c * c + s * s, 3 * c * s, 4 * s * s + c * c, 1.0);
    QVERIFY(std::abs(e.semiMajor - 2.0) < 1e-12 && std::abs(e.semiMinor - 1.0) < 1e-12);
    QVERIFY(std::abs(e.angleRad - a) < 1e-12);
  }

  void automaticComponents() {
    LiveLocalizationModel model(&project_);
    sensors::SimulatedSource sim;
    model.setSource(&sim);
    QCOMPARE(model.activeSet(), ComponentSet::F);  // nothing known yet
    sim.tick();
    QCOMPARE(model.activeSet(), ComponentSet::HZ);
    QVERIFY(model.componentReason().contains(QStringLiteral("gravity")));
    model.setOrientationFixed(true, QStringLiteral("the simulator holds the device at a fixed heading"));
    QCOMPARE(model.activeSet(), ComponentSet::XYZ);
    QVERIFY(model.componentReason().contains(QStringLiteral("fixed heading")));
    model.setOrientationFixed(false);
    model.setChoice(LiveLocalizationModel::Choice::F);
    QCOMPARE(model.activeSet(), ComponentSet::F);
    QVERIFY(model.componentReason().startsWith(QStringLiteral("Chosen by hand")));
    model.setChoice(LiveLocalizationModel::Choice::Automatic);

    Walk bare = project_.currentSite()->walks[0];  // a magnetometer without an accelerometer
    for (auto& s : bare.samples) s.accel.reset();
    sensors::ReplaySource replay(bare);
    model.setSource(&replay);
    model.processSample(bare.samples.front());
    QCOMPARE(model.activeSet(), ComponentSet::F);
    QVERIFY(model.componentReason().contains(QStringLiteral("no gravity")));
    // Forcing H, Z on it rejects every sample with the reason instead of guessing.
    model.setChoice(LiveLocalizationModel::Choice::HZ);
    model.processSample(bare.samples[1]);
    QCOMPARE(model.snapshot().rejected, qint64(1));
    QVERIFY(!model.snapshot().lastError.isEmpty());
  }

  void offMapWarning() {
    LiveLocalizationModel model(&project_);
    sensors::SimulatedSource sim;
    sim.setPosition({6.5, 4.5});
    RawSample last;
    connect(&sim, &sensors::SampleSource::sampleReceived, this, [&](const RawSample& s) { last = s; });
    model.setSource(&sim);
    for (int i = 0; i < 30; ++i) sim.tick();  // 3 s in the surveyed house
    QVERIFY(!model.snapshot().offMap);
    QVERIFY(model.snapshot().worstDeviation < LiveLocalizationModel::kOffMapSigmas);
    // An uncalibrated sensor: a 60 uT hard-iron offset, fed by hand at 10 Hz.
    double t = last.t;
    auto feed = [&](int n, const Vec3& offset) {
      for (int i = 0; i < n; ++i) {
        RawSample s = last;
        s.t = (t += 0.1);
        s.mag += offset;
        model.processSample(s);
      }
    };
    feed(3, Vec3(60, 0, 0));
    QVERIFY2(!model.snapshot().offMap, "0.3 s is a transient, not yet a warning");
    feed(5, Vec3(60, 0, 0));
    QVERIFY(model.snapshot().offMap);
    feed(3, Vec3::Zero());
    QVERIFY(model.snapshot().offMap);  // hysteresis
    feed(6, Vec3::Zero());
    QVERIFY(!model.snapshot().offMap);
  }

  void bandWarningFromTheGaussianProcessMap() {
    LiveLocalizationModel model(&project_);
    sensors::SimulatedSource sim;
    sim.setPosition({6.5, 4.5});
    RawSample last;
    connect(&sim, &sensors::SampleSource::sampleReceived, this, [&](const RawSample& s) { last = s; });
    model.setSource(&sim);
    for (int i = 0; i < 30; ++i) sim.tick();
    // In the surveyed house the reading is inside the map's band.
    QVERIFY(std::isfinite(model.snapshot().bandZ));
    QVERIFY2(std::abs(model.snapshot().bandZ) < LiveLocalizationModel::kBandZ,
             qPrintable(QString::number(model.snapshot().bandZ)));
    QVERIFY(!model.snapshot().outOfBand);
    double t = last.t;
    auto feed = [&](int n, const Vec3& offset) {
      for (int i = 0; i < n; ++i) {
        RawSample s = last;
        s.t = (t += 0.1);
        s.mag += offset;
        model.processSample(s);
      }
    };
    feed(3, Vec3(0, 0, -40));
    QVERIFY2(!model.snapshot().outOfBand, "0.3 s is a transient");
    feed(5, Vec3(0, 0, -40));
    QVERIFY(model.snapshot().outOfBand);
    QVERIFY(std::abs(model.snapshot().bandZ) > LiveLocalizationModel::kBandZ);
    feed(8, Vec3::Zero());
    QVERIFY(!model.snapshot().outOfBand);
  }

  void updatesAreCoalescedButEverySampleCounts() {
    LiveLocalizationModel model(&project_);
    sensors::SimulatedSource sim;
    sim.setRate(200.0);
    sim.setPath({{2, 2}, {12, 2}, {12, 12}}, 1.0);
    model.setSource(&sim);
    QSignalSpy spy(&model, &LiveLocalizationModel::updated);
    constexpr int kN = 2000;  // 10 s at 200 Hz, in one burst
    for (int i = 0; i < kN; ++i) sim.tick();
    QCOMPARE(model.snapshot().samples, qint64(kN));
    QVERIFY(spy.count() <= 2);  // the first sample's component decision may reset once
    spy.clear();
    QTRY_COMPARE(spy.count(), 1);  // one frame for the whole burst (QTRY: a loaded CI box is slow)
    QTest::qWait(3 * LiveLocalizationModel::kPublishIntervalMs);
    QCOMPARE(spy.count(), 1);      // and no more without new samples
    const double us = model.snapshot().costMicros;
    qInfo("per-sample cost on the demo house (217 cells, H,Z): %.1f us; 200 Hz allows 5000 us", us);
    QVERIFY2(us < 5000.0, qPrintable(QString::number(us)));  // keeps up with 200 Hz, by a wide margin
    QVERIFY(std::abs(model.snapshot().rateHz - 200.0) < 1.0);
    QVERIFY(model.snapshot().errorCount == kN);
  }

  void knownRoomRestrictsTheEstimate() {
    LiveLocalizationModel model(&project_);
    const int kitchen = static_cast<int>(model.roomNames().indexOf(QStringLiteral("Kitchen")));
    QVERIFY(kitchen >= 0);
    model.setRoom(kitchen);
    for (const auto& s : project_.currentSite()->walks[0].samples) model.processSample(s);
    model.flush();
    QCOMPARE(model.snapshot().mapRoom, QStringLiteral("Kitchen"));
    const FingerprintDb db(project_.currentSite()->fingerprints, project_.currentSite()->site);
    for (int i : model.snapshot().kBest) QCOMPARE(db.room(static_cast<size_t>(i)), kitchen);  // all in the room
    QVERIFY(db.room_of({model.snapshot().position.x(), model.snapshot().position.y()}) == kitchen);
  }

  void costOnTenThousandCells() {
    // The scale: 10^4 cells (a 100 m x 100 m floor at 1 m). Printed, and held to the budget
    // of a 200 Hz sensor; the precise number belongs to a benchmark.
    lodestone::Project big;
    big.name = "big";
    SiteData sd;
    sd.site.name = "Hall";
    std::mt19937_64 rng(3);
    std::normal_distribution<double> field(0.0, 5.0);
    for (int y = 0; y < 100; ++y)
      for (int x = 0; x < 100; ++x) {
        Fingerprint fp;
        fp.position = {x + 0.5, y + 0.5};
        fp.mean = compute_components(Vec3(field(rng), 20 + field(rng), -44 + field(rng)), Vec3(0, 0, 9.81));
        sd.fingerprints.push_back(fp);
      }
    big.sites.push_back(std::move(sd));
    models::ProjectModel project;
    project.setProject(std::move(big));
    LiveLocalizationModel model(&project);
    QCOMPARE(model.fingerprintCount(), 10000);
    RawSample s;
    s.accel = Vec3(0, 0, 9.81);
    QElapsedTimer frame;
    qint64 frameNs = 0;
    for (int i = 0; i < 1000; ++i) {
      s.t = 0.005 * i;
      s.mag = Vec3(field(rng), 20 + field(rng), -44 + field(rng));
      model.processSample(s);
      if (i % 8 == 7) {  // 25 Hz frames at 200 Hz
        frame.start();
        model.flush();
        frameNs += frame.nsecsElapsed();
      }
    }
    const double us = model.snapshot().costMicros;
    qInfo("10^4 cells, H,Z: %.1f us per sample, %.2f ms per published frame (posterior image %dx%d)", us,
          1e-6 * static_cast<double>(frameNs) / 125.0, model.posteriorImage().width(), model.posteriorImage().height());
    QVERIFY2(us < 5000.0, qPrintable(QString::number(us)));
  }

  void siteChangeRebuildsTheDatabase() {
    LiveLocalizationModel model(&project_);
    QSignalSpy spy(&model, &LiveLocalizationModel::settingsChanged);
    const int house = model.fingerprintCount();
    project_.setCurrentSiteIndex(1);
    QVERIFY(spy.count() >= 1);
    QVERIFY(model.fingerprintCount() != house);
    QCOMPARE(model.databaseName(), QStringLiteral("Street"));
    QVERIFY(!model.snapshot().valid);
  }
 private:
  models::ProjectModel project_;
};

QTEST_MAIN(TestLiveLocalizationBehaviour)
#include "test_live_localization_behaviour.moc"
