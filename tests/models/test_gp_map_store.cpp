// GpMapStore: one map per site and component, reused while its inputs are unchanged, refitted
// after an edit, its fit kept in the project file so a reopened project builds its map without
// fitting; too few readings give a message, not a map. HeatmapModel's Gaussian-process views and
// the Localize page's band use it.
#include <cmath>

#include <QTemporaryDir>
#include <QtTest>

#include "demo_fixture.h"
#include "gp_map_store.h"
#include "heatmap_model.h"
#include "project_model.h"

using lodestone::Component;
using lodestone::models::GpMapStore;
using lodestone::models::HeatmapModel;
using lodestone::models::ProjectModel;

class TestGpMapStore : public QObject {
  Q_OBJECT

 private slots:
  void mapIsReusedUntilItsInputsChange() {
    ProjectModel project;
    project.setProject(lodestone::testing::demoProject());
    GpMapStore* store = project.gpMaps();
    const int before = store->fitCount();
    QString error;
    const auto a = store->map(0, Component::F, &error);
    QVERIFY2(a, qPrintable(error));
    QCOMPARE(store->fitCount(), before + 1);
    QVERIFY(!a->fromCache);
    QCOMPARE(store->map(0, Component::F).get(), a.get());
    QCOMPARE(store->fitCount(), before + 1);
    // A new fingerprint is a new input: a new fit, while the old map stays valid for its holder.
    lodestone::Fingerprint fp = lodestone::testing::demoProject().sites[0].fingerprints[3];
    fp.id = 0;
    fp.position = {0.25, 0.25};
    QVERIFY(project.addFingerprint(0, fp) > 0);
    const auto b = store->map(0, Component::F);
    QVERIFY(b && b.get() != a.get());
    QCOMPARE(store->fitCount(), before + 2);
    QVERIFY(std::isfinite(a->map.predict(3, 3).mean_ut));
  }

  void reopenedProjectBuildsItsMapFromTheStoredFit() {
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("house.lodestone"));
    lodestone::GpHyper fitted;
    {
      ProjectModel project;
      project.setProject(lodestone::testing::demoProject());
      QString error;
      QVERIFY2(project.saveFile(path, &error), qPrintable(error));
      const auto m = project.gpMaps()->map(0, Component::F, &error);
      QVERIFY2(m, qPrintable(error));
      fitted = m->hyper;
    }
    ProjectModel reopened;
    QString error;
    QVERIFY2(reopened.loadFile(path, &error), qPrintable(error));
    const int fits = reopened.gpMaps()->fitCount();
    const auto m = reopened.gpMaps()->map(0, Component::F, &error);
    QVERIFY2(m, qPrintable(error));
    QVERIFY(m->fromCache);
    QCOMPARE(reopened.gpMaps()->fitCount(), fits);
    QCOMPARE(m->hyper.length_scale_m, fitted.length_scale_m);
    QCOMPARE(m->hyper.signal_sd_ut, fitted.signal_sd_ut);
    QCOMPARE(m->hyper.calibration_sd_ut, fitted.calibration_sd_ut);
  }

  void tooFewReadingsGiveAMessage() {
    lodestone::Project p = lodestone::testing::demoProject();
    auto& house = p.sites[0];
    house.fingerprints.resize(2);
    house.walks.clear();
    ProjectModel project;
    project.setProject(std::move(p));
    QString error;
    QVERIFY(!project.gpMaps()->map(0, Component::F, &error));
    QVERIFY2(error.contains(QStringLiteral("at least 3")), qPrintable(error));
    HeatmapModel heatmap(&project);
    heatmap.setMode(HeatmapModel::Mode::GaussianProcess);
    QVERIFY(!heatmap.hasData());
    QVERIFY2(heatmap.errorString().contains(QStringLiteral("at least 3")), qPrintable(heatmap.errorString()));
  }

  void heatmapShowsTheMeanAndTheSd() {
    ProjectModel project;
    project.setProject(lodestone::testing::demoProject());
    HeatmapModel heatmap(&project);
    heatmap.setMode(HeatmapModel::Mode::GaussianProcess);
    QVERIFY2(heatmap.hasData(), qPrintable(heatmap.errorString()));
    QVERIFY(!heatmap.isUncertainty());
    // The mean follows the fingerprints it was fitted to (F varies by about 5 uT over the house; the
    // map smooths the steepest peak, next to the stove, by a few uT).
    const auto& fps = lodestone::testing::demoProject().sites[0].fingerprints;
    double worst = 0, ss = 0;
    for (const auto& fp : fps) {
      const double d = heatmap.valueAt(QPointF(fp.position.x, fp.position.y)) - fp.mean[static_cast<int>(Component::F)];
      worst = std::max(worst, std::abs(d));
      ss += d * d;
    }
    qInfo("GP mean at the fingerprints: rms %.3f, worst %.3f uT", std::sqrt(ss / fps.size()), worst);
    QVERIFY2(std::sqrt(ss / fps.size()) < 0.6, qPrintable(QString::number(std::sqrt(ss / fps.size()))));
    heatmap.setShowUncertainty(true);
    QVERIFY(heatmap.isUncertainty());
    QVERIFY(heatmap.title().startsWith(QStringLiteral("sd of F")));
    QCOMPARE(heatmap.rangeMin(), 0.0);
    // Known best at a fingerprint, worse between cells, worst where nothing was measured: the
    // obstacle in Bedroom 1 (0-2, 15-16) is unmeasured but still inside the walkable mask's rooms.
    const double atFp = heatmap.valueAt(QPointF(fps[10].position.x, fps[10].position.y));
    QVERIFY(std::isfinite(atFp) && atFp >= 0.0);
    QVERIFY(heatmap.rangeMax() > atFp);
    QVERIFY(atFp < 1.5);
  }
};

QTEST_GUILESS_MAIN(TestGpMapStore)
#include "test_gp_map_store.moc"
