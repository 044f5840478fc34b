// LiveLocalizationModel's accuracy on the demo house: a replayed walk is localized exactly as the
// core does it, beats the centroid guess, puts its posterior mass near the truth; trails are sane.
#include <cmath>

#include <QSignalSpy>
#include <QtTest>

#include "demo_fixture.h"
#include "live_localization_model.h"
#include "project_model.h"
#include "replay_source.h"

using namespace lodestone;
using models::LiveLocalizationModel;

namespace {

struct WalkRun {
  double mean = 0, centroid = 0, core = 0;
  qint64 n = 0;
  ComponentSet set = ComponentSet::F;  // what the model compared
};

// Replays walk w at full speed through the model; the same samples through a core Localizer and
// against the fingerprints' centroid give the reference numbers.
WalkRun replay(LiveLocalizationModel& model, const SiteData& sd, const Walk& walk, LiveLocalizationModel::Choice c) {
  model.setChoice(c);
  sensors::ReplaySource src(walk);
  src.setSpeed(0.0);
  model.setSource(&src);
  QSignalSpy done(&src, &sensors::ReplaySource::finished);
  src.start();
  if (!done.wait(20000)) return {};
  model.flush();
  WalkRun r;
  r.mean = model.snapshot().meanError;
  r.n = model.snapshot().errorCount;
  r.set = model.activeSet();
  Point2 centre{0, 0};
  for (const auto& fp : sd.fingerprints) centre = {centre.x + fp.position.x, centre.y + fp.position.y};
  centre = {centre.x / sd.fingerprints.size(), centre.y / sd.fingerprints.size()};
  const FingerprintDb db(sd.fingerprints, sd.site);
  LocalizerParams params;
  params.model.components = model.activeSet();
  const Localizer loc(db, params);
  qint64 n = 0;
  for (size_t i = 0; i < walk.samples.size(); ++i) {
    const auto truth = walk.position_of_sample(i);
    if (!truth) continue;
    r.centroid += distance(*truth, centre);
    r.core += distance(loc.locate(walk.samples[i].components()).position, *truth);
    ++n;
  }
  r.centroid /= static_cast<double>(n);
  r.core /= static_cast<double>(n);
  model.setSource(nullptr);
  return r;
}

// Mean over the walk of the posterior mass within 1.5 m of the truth divided by the share of cells
// there: 1 for a likelihood that ignores the reading, more the better it points at the truth.
double meanLift(LiveLocalizationModel& model, const SiteData& sd, const Walk& walk) {
  const FingerprintDb db(sd.fingerprints, sd.site);
  model.reset();
  double lift = 0;
  int n = 0;
  for (size_t i = 0; i < walk.samples.size(); ++i) {
    model.processSample(walk.samples[i]);
    const auto truth = walk.position_of_sample(i);
    const std::vector<double>& w = model.weights();
    double mass = 0;
    int near = 0;
    for (size_t j = 0; j < db.size(); ++j)
      if (distance(db.position(j), *truth) <= 1.5) {
        mass += w[j];
        ++near;
      }
    if (near == 0 || w.empty()) continue;
    lift += mass / (static_cast<double>(near) / static_cast<double>(db.size()));
    ++n;
  }
  return n ? lift / n : 0.0;
}

}  // namespace

class TestLiveLocalizationModel : public QObject {
  Q_OBJECT

 private slots:
  void init() { project_.setProject(testing::demoProject()); }

  void replayedWalkIsLocalized() {
    LiveLocalizationModel model(&project_);
    const SiteData& sd = *project_.currentSite();
    for (size_t w = 0; w < sd.walks.size(); ++w) {
      const WalkRun hz = replay(model, sd, sd.walks[w], LiveLocalizationModel::Choice::Automatic);
      QCOMPARE(hz.set, ComponentSet::HZ);  // the walk carries an accelerometer
      const WalkRun f = replay(model, sd, sd.walks[w], LiveLocalizationModel::Choice::F);
      const WalkRun xyz = replay(model, sd, sd.walks[w], LiveLocalizationModel::Choice::XYZ);
      qInfo("  X'Y'Z' (wrong for this walk: it faces where it goes) %.2f m", xyz.mean);
      qInfo("walk %zu (%lld samples): mean error H,Z %.2f m, F %.2f m, centroid guess %.2f m", w + 1,
            static_cast<long long>(hz.n), hz.mean, f.mean, hz.centroid);
      QCOMPARE(hz.n, static_cast<qint64>(sd.walks[w].samples.size()));
      // The model adds nothing to the core's estimates: the same mean to rounding.
      QVERIFY2(std::abs(hz.mean - hz.core) < 1e-9, qPrintable(QString::number(hz.mean - hz.core)));
      QVERIFY(std::abs(f.mean - f.core) < 1e-9);
      // One sample at a time, globally, Algorithm 1 is weak on this house (the paper's finding, and
      // `lodestone-cli localize` gives the same 3.4 m for H, Z): the bound a broken likelihood fails
      // is the centroid guess, which a reading-blind (uniform) posterior reproduces exactly, and
      // the measured 3.39 / 3.40 m of the two walks with a little headroom. The sharper check of
      // the likelihood is posteriorConcentratesNearTheTruth().
      QVERIFY2(hz.mean < 0.95 * hz.centroid, qPrintable(QString::number(hz.mean)));
      QVERIFY2(hz.mean < 3.6, qPrintable(QString::number(hz.mean)));
      QVERIFY2(f.mean < hz.centroid, qPrintable(QString::number(f.mean)));
    }
  }

  void theBoundsRejectReadingsFromElsewhere() {
    // Negative control: the walk's readings played in reverse order against its own ground truth,
    // i.e. an informative but wrong likelihood. It must fail the bound the test above applies.
    LiveLocalizationModel model(&project_);
    const SiteData& sd = *project_.currentSite();
    Walk broken = sd.walks[0];
    const size_t n = broken.samples.size();
    for (size_t i = 0; i < n; ++i) broken.samples[i].mag = sd.walks[0].samples[n - 1 - i].mag;
    const WalkRun r = replay(model, sd, broken, LiveLocalizationModel::Choice::HZ);
    const double lift = meanLift(model, sd, broken);
    qInfo("readings from elsewhere: mean error %.2f m (centroid guess %.2f m), lift %.1f", r.mean, r.centroid, lift);
    QVERIFY(r.mean >= 0.95 * r.centroid);
    QVERIFY(lift < 3.0);
  }

  void posteriorConcentratesNearTheTruth() {
    // The sharper test of the likelihood than the mean error: where the posterior mass goes.
    LiveLocalizationModel model(&project_);
    const SiteData& sd = *project_.currentSite();
    for (size_t w = 0; w < sd.walks.size(); ++w) {
      const double lift = meanLift(model, sd, sd.walks[w]);
      qInfo("walk %zu, H,Z: posterior mass within 1.5 m of the truth is %.1f x the uniform share", w + 1, lift);
      QVERIFY2(lift > 3.0, qPrintable(QString::number(lift)));  // measured 7.1 and 7.5
    }
  }

  void trailAndEllipseAreSane() {
    LiveLocalizationModel model(&project_);
    model.setTrailCapacity(50);
    const SiteData& sd = *project_.currentSite();
    replay(model, sd, sd.walks[0], LiveLocalizationModel::Choice::Automatic);
    // setSource(nullptr) reset the model: run the walk again by hand, without a source.
    const Walk& walk = sd.walks[0];
    for (const auto& s : walk.samples) model.processSample(s);
    model.flush();
    const models::LiveSnapshot& snap = model.snapshot();
    QVERIFY(snap.valid);
    QCOMPARE(model.trail().size(), qsizetype(50));             // bounded ring
    QCOMPARE(model.trail().last(), snap.position);  // newest last
    QVERIFY(model.truthTrail().isEmpty());           // no source, no truth
    const auto& e = snap.ellipse;
    QVERIFY(std::isfinite(e.semiMajor) && std::isfinite(e.semiMinor) && std::isfinite(e.angleRad));
    QVERIFY(e.semiMajor >= e.semiMinor);
    // At least a cell's own spread, at most the house's size.
    QVERIFY2(e.semiMinor >= models::kEllipse95 * std::sqrt(1.0 / 12.0) - 1e-9, qPrintable(QString::number(e.semiMinor)));
    QVERIFY(e.semiMajor < 25.0);
    QCOMPARE(snap.kBest.size(), qsizetype(5));
    QCOMPARE(snap.kBest.first(), snap.mapIndex);
    QVERIFY(!model.posteriorImage().isNull());
    QVERIFY(snap.costMicros > 0.0);
  }

 private:
  models::ProjectModel project_;
};

QTEST_MAIN(TestLiveLocalizationModel)
#include "test_live_localization_model.moc"
