// FloorPlanModel: rooms and obstacles of the demo house, the unsurveyed cells (the paper's Figure 7
// slashes) and the placement of an embedded plan image in site metres.
#include <QBuffer>
#include <QImage>
#include <QtTest>

#include "demo_fixture.h"
#include "floor_plan_model.h"
#include "project_model.h"

using lodestone::models::FloorPlanModel;
using lodestone::models::ProjectModel;

class TestFloorPlanModel : public QObject {
  Q_OBJECT

 private slots:
  void roomsAndObstacles() {
    ProjectModel project;
    project.setProject(lodestone::testing::demoProject());
    FloorPlanModel model(&project);
    QCOMPARE(model.rooms().size(), 8);
    QCOMPARE(model.rooms().front().name, QStringLiteral("Living room"));
    QCOMPARE(model.rooms().front().labelPosition, QPointF(3.5, 3.5));
    QCOMPARE(model.obstacles().size(), 3);
    QVERIFY(!model.hasPlanImage());  // the demo embeds no image
    QVERIFY(model.bounds().contains(QRectF(0, 0, 14, 16)));
    QCOMPARE(model.fingerprintPositions().size(), project.fingerprintCount());
  }

  void unsurveyedCellsAreTheCabinets() {
    ProjectModel project;
    project.setProject(lodestone::testing::demoProject());
    FloorPlanModel model(&project);
    // 14 x 16 m fully covered by rooms; seven 1 m cells lie in built-in cabinets and wardrobes.
    const QList<QRectF> cells = model.unsurveyedCells();
    QCOMPARE(cells.size(), 7);
    QVERIFY(cells.contains(QRectF(11, 8, 1, 1)));
    QVERIFY(cells.contains(QRectF(0, 15, 1, 1)));
    QVERIFY(cells.contains(QRectF(13, 15, 1, 1)));
    // Dropping a fingerprint leaves a hole to slash.
    lodestone::Project p = lodestone::testing::demoProject();
    auto& fps = p.sites[0].fingerprints;
    const auto gone = fps[40].position;
    fps.erase(fps.begin() + 40);
    project.setProject(std::move(p));
    QCOMPARE(model.unsurveyedCells().size(), 8);
    QVERIFY(model.unsurveyedCells().contains(QRectF(gone.x - 0.5, gone.y - 0.5, 1, 1)));
  }

  void embeddedImageIsPlacedInMetres() {
    lodestone::Project p = lodestone::testing::demoProject();
    auto& plan = p.sites[0].site.plan;
    QImage img(700, 800, QImage::Format_RGB32);
    img.fill(Qt::white);
    QByteArray png;
    QBuffer buf(&png);
    QVERIFY(buf.open(QIODevice::WriteOnly));
    QVERIFY(img.save(&buf, "PNG"));
    plan.image.assign(png.begin(), png.end());
    ProjectModel project;
    project.setProject(std::move(p));
    FloorPlanModel model(&project);
    QVERIFY(model.hasPlanImage());
    QCOMPARE(model.planImage().size(), QSize(700, 800));
    // Demo plan: 0.02 m/px, origin at pixel (0, 800), so the image spans 14 x 16 m from (0, 0).
    const QTransform t = model.pixelToSite();
    QCOMPARE(t.map(QPointF(0, 800)), QPointF(0, 0));
    QCOMPARE(t.map(QPointF(700, 0)), QPointF(14, 16));
    QCOMPARE(t.mapRect(QRectF(model.planImage().rect())), QRectF(0, 0, 14, 16));
  }
};

QTEST_GUILESS_MAIN(TestFloorPlanModel)
#include "test_floor_plan_model.moc"
