// HeatmapModel: in cell mode the image pixel under every fingerprint has that fingerprint's
// viridis colour; ranges, reversal, interpolation bounds and missing components behave.
#include <cmath>
#include <limits>

#include <QSignalSpy>
#include <QtTest>

#include "demo_fixture.h"
#include "field/colormap.h"
#include "heatmap_model.h"
#include "project_model.h"

using lodestone::Component;
using lodestone::models::HeatmapModel;
using lodestone::models::ProjectModel;

namespace {

// Image pixel under a site position, using only the model's published geometry.
QColor pixelAt(const HeatmapModel& m, double x, double y) {
  const QRectF r = m.siteRect();
  const QImage& img = m.image();
  const int col = static_cast<int>(std::floor((x - r.left()) / r.width() * img.width()));
  const int row = static_cast<int>(std::floor((r.bottom() - y) / r.height() * img.height()));
  return img.pixelColor(col, row);
}

bool near(const QColor& a, const lodestone::Rgba& b) {
  return std::abs(a.red() - b.r) <= 1 && std::abs(a.green() - b.g) <= 1 && std::abs(a.blue() - b.b) <= 1 &&
         a.alpha() == 255;
}

double fOf(const lodestone::Fingerprint& fp) { return fp.mean[static_cast<int>(Component::F)]; }

}  // namespace

class TestHeatmapModel : public QObject {
  Q_OBJECT

 private slots:
  void cellPixelsHaveTheFingerprintColour() {
    ProjectModel project;
    project.setProject(lodestone::testing::demoProject());
    HeatmapModel model(&project);
    QVERIFY2(model.hasData(), qPrintable(model.errorString()));
    const auto& fps = lodestone::testing::demoProject().sites[0].fingerprints;
    double lo = 1e9, hi = -1e9;
    for (const auto& fp : fps) {
      lo = std::min(lo, fOf(fp));
      hi = std::max(hi, fOf(fp));
    }
    QVERIFY(std::abs(model.rangeMin() - lo) < 1e-4);  // auto range: the raster is float
    QVERIFY(std::abs(model.rangeMax() - hi) < 1e-4);
    for (const auto& fp : fps) {
      const auto want = lodestone::viridis((fOf(fp) - model.rangeMin()) / (model.rangeMax() - model.rangeMin()));
      const QColor got = pixelAt(model, fp.position.x, fp.position.y);
      QVERIFY2(near(got, want), qPrintable(QStringLiteral("fingerprint at (%1, %2)").arg(fp.position.x).arg(fp.position.y)));
      QVERIFY(std::abs(model.valueAt(QPointF(fp.position.x, fp.position.y)) - fOf(fp)) < 1e-4);
      QVERIFY(model.siteRect().contains(fp.position.x, fp.position.y));
    }
    // A built-in cabinet (obstacle, no fingerprint) stays transparent.
    QCOMPARE(pixelAt(model, 12.5, 8.5).alpha(), 0);
    QVERIFY(std::isnan(model.valueAt(QPointF(12.5, 8.5))));
    QCOMPARE(model.title(), QString::fromUtf8("F [\u00b5T]"));
  }

  void fixedRangeAndReversal() {
    ProjectModel project;
    project.setProject(lodestone::testing::demoProject());
    HeatmapModel model(&project);
    QSignalSpy changed(&model, &HeatmapModel::changed);
    model.setFixedRange(40.0, 60.0);
    QCOMPARE(changed.count(), 1);
    QVERIFY(!model.autoRange());
    QCOMPARE(model.rangeMin(), 40.0);
    QCOMPARE(model.rangeMax(), 60.0);
    model.setFixedRange(5.0, 5.0);  // rejected
    QCOMPARE(model.rangeMin(), 40.0);
    const auto& fp = lodestone::testing::demoProject().sites[0].fingerprints.front();
    QVERIFY(near(pixelAt(model, fp.position.x, fp.position.y), lodestone::viridis((fOf(fp) - 40.0) / 20.0)));
    model.setReversed(true);
    QVERIFY(near(pixelAt(model, fp.position.x, fp.position.y), lodestone::viridis((fOf(fp) - 40.0) / 20.0, true)));
    QCOMPARE(model.rampColor(0.0), QColor(253, 231, 37));  // reversed viridis starts at yellow
    model.setAutoRange(true);
    QVERIFY(model.rangeMax() > model.rangeMin());
  }

  void interpolationStaysWithinTheData() {
    ProjectModel project;
    project.setProject(lodestone::testing::demoProject());
    HeatmapModel model(&project);
    const double lo = model.rangeMin(), hi = model.rangeMax();
    model.setMode(HeatmapModel::Mode::Interpolated);
    QVERIFY(model.hasData());
    // Inverse-distance weights are a convex combination: never outside the measured range.
    const auto& r = model.raster();
    int finite = 0;
    for (float v : r.values)
      if (std::isfinite(v)) {
        ++finite;
        QVERIFY(v >= lo - 1e-3 && v <= hi + 1e-3);
      }
    QVERIFY(finite > r.width * r.height / 3);
    QCOMPARE(model.image().size(), QSize(r.width, r.height));
  }

  void everyComponentRenders() {
    ProjectModel project;
    project.setProject(lodestone::testing::demoProject());
    HeatmapModel model(&project);
    for (Component c : {Component::Xs, Component::Ys, Component::Zs, Component::Hs, Component::V, Component::H}) {
      QVERIFY(model.componentAvailable(c));
      model.setComponent(c);
      QVERIFY2(model.hasData(), qPrintable(model.errorString()));
    }
  }

  void missingComponentIsReportedNotDrawn() {
    lodestone::Project p = lodestone::testing::demoProject();
    for (auto& fp : p.sites[0].fingerprints) fp.mean[static_cast<int>(Component::V)] = std::nan("");
    ProjectModel project;
    project.setProject(std::move(p));
    HeatmapModel model(&project);
    QVERIFY(!model.componentAvailable(Component::V));
    model.setComponent(Component::V);
    QVERIFY(!model.hasData());
    QVERIFY(!model.errorString().isEmpty());
    project.setProject(lodestone::Project{});  // no site at all
    QVERIFY(!model.hasData());
    QVERIFY(model.image().isNull());
  }
};

QTEST_GUILESS_MAIN(TestHeatmapModel)
#include "test_heatmap_model.moc"
