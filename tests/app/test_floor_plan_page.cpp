// The Floor plan page driven as a surveyor would, offscreen, on the demo house: import a plan
// image, set the scale by two mouse clicks on the view and a typed distance, draw a room, mark an
// obstacle, turn the axes by clicking along +x, add a floor through its dialogs, undo; the core
// and the project file follow each step. Then the heatmap: the pixels on screen inside a cell
// carry that cell's colour, which is the legend's colour for its value; a difference map against a
// second survey; the PNG export; screenshots of the pages for review.
#include <cmath>
#include <functional>

#include <QApplication>
#include <QComboBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QGraphicsItem>
#include <QImage>
#include <QInputDialog>
#include <QLabel>
#include <QLineEdit>
#include <QMessageBox>
#include <QPainter>
#include <QPushButton>
#include <QTableView>
#include <QTemporaryDir>
#include <QTimer>
#include <QToolButton>
#include <QUndoStack>
#include <QtTest>

#include "color_legend.h"
#include "demo_fixture.h"
#include "floor_plan_model.h"
#include "floor_plan_page.h"
#include "floor_plan_tools.h"
#include "floor_plan_view.h"
#include "geo_reference_dialog.h"
#include "heatmap_model.h"
#include "io/project_file.h"
#include "project_model.h"
#include "site_statistics_model.h"
#include "statistics_page.h"

using namespace lodestone;
using Tool = app::FloorPlanTools::Tool;

class TestFloorPlanPage : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() {
    QDir().mkpath(QStringLiteral(LODESTONE_SCREENSHOT_DIR));
    project_.setAutosaveFolder(dir_.path());
    project_.setProject(testing::demoProject());
    page_ = std::make_unique<app::FloorPlanPage>(&project_);
    page_->resize(1400, 900);
    page_->show();
    QVERIFY(QTest::qWaitForWindowExposed(page_.get()));
  }

  void screenPixelsCarryTheCellColourOfTheLegend() {
    page_->view()->setMapOpacity(1.0);
    page_->view()->setPointsVisible(false);
    page_->view()->fitSite();
    QTest::qWait(20);
    const QImage shot = page_->view()->viewport()->grab().toImage();
    const models::HeatmapModel* hm = page_->heatmapModel();
    const app::ColorLegend* legend = page_->legend();
    QCOMPARE(legend->rangeMin(), hm->rangeMin());
    QCOMPARE(legend->rangeMax(), hm->rangeMax());
    QCOMPARE(legend->title(), hm->title());
    const double cell = project_.currentSite()->site.grid_cell_m;
    int checked = 0;
    for (const Fingerprint& fp : project_.currentSite()->fingerprints) {
      if (project_.currentSite()->site.in_obstacle(fp.position)) continue;
      const double f = fp.mean[static_cast<int>(Component::F)];
      // A quarter cell off the centre: away from the point marker and the cell edges.
      const QPointF probe(fp.position.x + cell / 4, fp.position.y - cell / 4);
      const QPoint at = viewPoint(probe);
      if (!shot.rect().contains(at) || nearLabel(probe)) continue;
      if (at.x() < 220 && at.y() > shot.height() - 70) continue;  // under the scale bar
      const QColor seen = shot.pixelColor(at);
      const QColor want = hm->colorForValue(f);
      QVERIFY2(std::abs(seen.red() - want.red()) <= 3 && std::abs(seen.green() - want.green()) <= 3 &&
                   std::abs(seen.blue() - want.blue()) <= 3,
               qPrintable(QStringLiteral("cell at %1,%2: seen %3, want %4")
                              .arg(fp.position.x).arg(fp.position.y).arg(seen.name(), want.name())));
      // The legend's ramp at this value's fraction is the same colour.
      const double t = (f - legend->rangeMin()) / (legend->rangeMax() - legend->rangeMin());
      const QColor ramp = hm->rampColor(t);
      QVERIFY(std::abs(ramp.red() - want.red()) <= 1 && std::abs(ramp.blue() - want.blue()) <= 1);
      ++checked;
    }
    QVERIFY2(checked > 150, qPrintable(QString::number(checked)));  // of 224 fingerprints
    page_->view()->setPointsVisible(true);
    page_->view()->setMapOpacity(0.75);
  }

  void importThenScaleByTwoClicksAndADistance() {
    // A plan drawn like an architect's: the demo house's rooms at 50 px/m on a 700 x 800 image.
    const SiteData& sd = *project_.currentSite();
    QImage img(700, 800, QImage::Format_RGB32);
    img.fill(QColor(252, 250, 245));
    {
      QPainter p(&img);
      p.setPen(QPen(QColor(40, 40, 40), 4));
      for (const auto& room : sd.site.rooms) {
        QPolygonF poly;
        for (const auto& pt : room.outline) poly << QPointF(pt.x / 0.02, 800 - pt.y / 0.02);
        p.drawPolygon(poly);
      }
    }
    const QString path = dir_.filePath(QStringLiteral("house.png"));
    QVERIFY(img.save(path));
    QVERIFY(page_->tools()->importPlanFile(path));
    QVERIFY(page_->floorPlanModel()->hasPlanImage());
    QCOMPARE(project_.currentSite()->site.plan.metres_per_pixel, 0.02);  // a surveyed site keeps its frame
    page_->view()->fitSite();

    const Fingerprint fp0 = project_.currentSite()->fingerprints[5];
    double u0 = 0, v0 = 0;
    project_.currentSite()->site.plan.to_pixel(fp0.position, u0, v0);

    // The house's south wall, 0..14 m, is actually 17.5 m long: the plan was drawn at 1:1.25.
    page_->tools()->setTool(Tool::Scale);
    const QPoint a = viewPoint({0.0, 0.0}), b = viewPoint({14.0, 0.0});
    auto* apply = page_->findChild<QPushButton*>(QStringLiteral("applyScaleButton"));
    QTest::mouseClick(page_->view()->viewport(), Qt::LeftButton, {}, a);
    QCOMPARE(page_->tools()->pendingPoints(), 1);
    const QPoint applyAt = apply->mapTo(page_.get(), QPoint(0, 0));
    QTest::mouseClick(page_->view()->viewport(), Qt::LeftButton, {}, b);
    QCOMPARE(page_->tools()->pendingPoints(), 2);
    // The instruction changed length, but Apply stayed where it was, and waits for a distance.
    QCOMPARE(apply->mapTo(page_.get(), QPoint(0, 0)), applyAt);
    QVERIFY(!apply->isEnabled());
    auto* distance = page_->findChild<QDoubleSpinBox*>(QStringLiteral("scaleDistance"));
    QVERIFY(distance);
    QCOMPARE(distance->value(), 0.0);
    distance->clear();
    QTest::keyClicks(distance, QStringLiteral("17.5"));
    QTest::keyClick(distance, Qt::Key_Enter);
    QCOMPARE(distance->value(), 17.5);
    QVERIFY(apply->isEnabled());
    grab(page_.get(), "floor_plan_scale_tool.png");
    QTest::mouseClick(apply, Qt::LeftButton);

    // The clicks land on whole screen pixels: expect 0.025 m/px to within the click error.
    const double mpp = project_.currentSite()->site.plan.metres_per_pixel;
    QVERIFY2(std::abs(mpp - 0.025) < 0.025 * 0.02, qPrintable(QString::number(mpp)));
    // Every fingerprint stays on its plan pixel; its metres grew with the scale.
    double u1 = 0, v1 = 0;
    const Fingerprint fp1 = project_.currentSite()->fingerprints[5];
    project_.currentSite()->site.plan.to_pixel(fp1.position, u1, v1);
    QVERIFY(std::abs(u1 - u0) < 1e-6 && std::abs(v1 - v0) < 1e-6);
    QVERIFY(std::abs(fp1.position.x - fp0.position.x * mpp / 0.02) < 1e-9);
    QVERIFY(page_->findChild<QLabel*>(QStringLiteral("scaleLabel"))->text().contains(QStringLiteral("m/px")));

    // A short reference is flagged before it is applied.
    page_->tools()->setTool(Tool::Scale);
    QTest::mouseClick(page_->view()->viewport(), Qt::LeftButton, {}, viewPoint({2.0, 2.0}));
    QTest::mouseClick(page_->view()->viewport(), Qt::LeftButton, {}, viewPoint({3.0, 2.0}));
    distance->setValue(1.0);
    QVERIFY(page_->findChild<QLabel*>(QStringLiteral("scaleCheck"))->text().contains(QStringLiteral("short reference")));
    page_->tools()->cancelShape();
    page_->tools()->setTool(Tool::Pan);

    // Undo from the page's button puts the old scale back, and every fingerprint with it.
    QTest::mouseClick(page_->findChild<QToolButton*>(QStringLiteral("undoButton")), Qt::LeftButton);
    QCOMPARE(project_.currentSite()->site.plan.metres_per_pixel, 0.02);
    QVERIFY(std::abs(project_.currentSite()->fingerprints[5].position.x - fp0.position.x) < 1e-9);
    page_->view()->fitSite();
  }

  void axisToolTurnsTheFrameAndUndoTurnsItBack() {
    const SiteData before = *project_.currentSite();
    QCOMPARE(before.site.plan.rotation_deg, 0.0);
    QVERIFY(!before.walks.empty());
    page_->view()->fitSite();
    QVERIFY(page_->tools()->axesItem()->isVisible());
    QCOMPARE(page_->tools()->axesItem()->scenePos(), QPointF(0, 0));  // drawn at the site origin
    auto* axisButton = page_->findChild<QToolButton*>(QStringLiteral("toolAxis"));
    QVERIFY(axisButton && axisButton->isEnabled());
    QTest::mouseClick(axisButton, Qt::LeftButton);
    QCOMPARE(page_->tools()->tool(), Tool::Axis);
    QVERIFY(page_->findChild<QLabel*>(QStringLiteral("toolHelp"))->text().contains(QStringLiteral("+x axis")));
    // The plan's "up" (site +y so far) becomes the site +x axis: a quarter turn.
    QTest::mouseClick(page_->view()->viewport(), Qt::LeftButton, {}, viewPoint({0.0, 6.0}));
    const SiteData& turned = *project_.currentSite();
    const double rot = turned.site.plan.rotation_deg;
    QVERIFY2(std::abs(rot - 90.0) < 0.5, qPrintable(QString::number(rot)));  // clicks land on whole pixels
    // Nothing moved on the plan: fingerprints and walk waypoints keep their image pixels.
    const auto pixel = [](const FloorPlan& plan, const Point2& p) {
      double u = 0, v = 0;
      plan.to_pixel(p, u, v);
      return QPointF(u, v);
    };
    for (const size_t k : {size_t(0), size_t(5), before.fingerprints.size() - 1}) {
      const QPointF a = pixel(before.site.plan, before.fingerprints[k].position);
      const QPointF b = pixel(turned.site.plan, turned.fingerprints[k].position);
      QVERIFY(std::abs(a.x() - b.x()) < 1e-6 && std::abs(a.y() - b.y()) < 1e-6);
    }
    const QPointF w0 = pixel(before.site.plan, before.walks[0].waypoints[1].position);
    const QPointF w1 = pixel(turned.site.plan, turned.walks[0].waypoints[1].position);
    QVERIFY(std::abs(w0.x() - w1.x()) < 1e-6 && std::abs(w0.y() - w1.y()) < 1e-6);
    // The 14 m x 16 m plan now lies 16 m along x and 14 m along y in the view.
    const QRectF span = page_->floorPlanModel()->pixelToSite().mapRect(QRectF(page_->floorPlanModel()->planImage().rect()));
    QVERIFY2(std::abs(span.width() - 16.0) < 0.2 && std::abs(span.height() - 14.0) < 0.2,
             qPrintable(QStringLiteral("%1 x %2").arg(span.width()).arg(span.height())));
    {
      const Project onDisk = ProjectFile::open(project_.filePath().toStdString()).load();
      QCOMPARE(onDisk.sites[0].site.plan.rotation_deg, rot);
    }
    page_->tools()->setTool(Tool::Pan);
    grab(page_.get(), "floor_plan_axis.png");

    QTest::mouseClick(page_->findChild<QToolButton*>(QStringLiteral("undoButton")), Qt::LeftButton);
    QCOMPARE(project_.currentSite()->site.plan.rotation_deg, 0.0);
    QVERIFY(std::abs(project_.currentSite()->fingerprints[5].position.x - before.fingerprints[5].position.x) < 1e-9);
    QVERIFY(std::abs(project_.currentSite()->walks[0].waypoints[1].position.y -
                     before.walks[0].waypoints[1].position.y) < 1e-9);
    QCOMPARE(ProjectFile::open(project_.filePath().toStdString()).load().sites[0].site.plan.rotation_deg, 0.0);
    page_->view()->fitSite();
  }

  void addFloorButtonAsksForANameAndSelectsTheFloor() {
    const int sites0 = project_.siteCount();
    QStringList warnings;
    // The dialogs are modal: answer each one from a timer, in order, checking what it is.
    QList<std::function<bool(QWidget*)>> answers;
    const auto typeName = [](const QString& text) {
      return [text](QWidget* w) {
        auto* dialog = qobject_cast<QInputDialog*>(w);
        if (!dialog) return false;
        dialog->setTextValue(text);
        dialog->accept();
        return true;
      };
    };
    const auto acknowledge = [&warnings](QWidget* w) {
      auto* box = qobject_cast<QMessageBox*>(w);
      if (!box) return false;
      warnings << box->text();
      box->accept();
      return true;
    };
    answers << typeName(QStringLiteral("House")) << acknowledge << typeName(QStringLiteral("  ")) << acknowledge
            << typeName(QStringLiteral("Loft")) << [](QWidget* w) {
                 auto* box = qobject_cast<QMessageBox*>(w);
                 if (!box || !box->button(QMessageBox::No)) return false;
                 box->button(QMessageBox::No)->click();  // import the plan later
                 return true;
               };
    QTimer poll;
    poll.setInterval(20);
    connect(&poll, &QTimer::timeout, this, [&answers] {
      QWidget* modal = QApplication::activeModalWidget();
      if (modal && modal->isVisible() && !answers.isEmpty() && answers.front()(modal)) answers.removeFirst();
    });
    poll.start();
    auto* add = page_->findChild<QPushButton*>(QStringLiteral("addFloorButton"));
    QVERIFY(add);
    QTest::mouseClick(add, Qt::LeftButton);  // returns when the last dialog is answered
    poll.stop();
    QVERIFY2(answers.isEmpty(), qPrintable(QString::number(answers.size())));
    QCOMPARE(warnings.size(), 2);
    QVERIFY2(warnings[0].contains(QStringLiteral("already a floor called")), qPrintable(warnings[0]));
    QVERIFY2(warnings[1].contains(QStringLiteral("needs a name")), qPrintable(warnings[1]));
    QCOMPARE(project_.siteCount(), sites0 + 1);
    QCOMPARE(project_.currentSiteName(), QStringLiteral("Loft"));
    QCOMPARE(page_->floorPlanModel()->siteName(), QStringLiteral("Loft"));
    QVERIFY(!page_->floorPlanModel()->hasPlanImage());
    QVERIFY(page_->findChild<QPushButton*>(QStringLiteral("importPlanButton"))->isEnabled());
    QCOMPARE(ProjectFile::open(project_.filePath().toStdString()).load().sites.back().site.name, std::string("Loft"));
    grab(page_.get(), "floor_plan_new_floor.png");

    // One undo step takes the floor away again, in the file too, and the House is current again.
    QTest::mouseClick(page_->findChild<QToolButton*>(QStringLiteral("undoButton")), Qt::LeftButton);
    QCOMPARE(project_.siteCount(), sites0);
    QCOMPARE(project_.currentSiteName(), QStringLiteral("House"));
    QCOMPARE(ProjectFile::open(project_.filePath().toStdString()).load().sites.size(), size_t(sites0));
    page_->view()->fitSite();
  }

  void geoReferenceDialogSetsTheSiteOnTheGlobeAsOneUndoStep() {
    const int street = project_.siteNames().indexOf(QStringLiteral("Street"));
    QVERIFY(street >= 0);
    project_.setCurrentSiteIndex(street);
    QVERIFY(!project_.currentSite()->site.geo);
    QString title;
    QTimer poll;  // the dialog is modal: fill it in and press OK once it is up
    poll.setInterval(20);
    connect(&poll, &QTimer::timeout, this, [&title] {
      auto* dialog = qobject_cast<app::GeoReferenceDialog*>(QApplication::activeModalWidget());
      if (!dialog || !dialog->isVisible()) return;
      title = dialog->windowTitle();
      dialog->findChild<QDoubleSpinBox*>(QStringLiteral("geoLatitude"))->setValue(51.2194);
      dialog->findChild<QDoubleSpinBox*>(QStringLiteral("geoLongitude"))->setValue(4.4025);
      dialog->findChild<QDoubleSpinBox*>(QStringLiteral("geoBearing"))->setValue(30.0);
      dialog->accept();
    });
    poll.start();
    auto* button = page_->findChild<QPushButton*>(QStringLiteral("geoReferenceButton"));
    QVERIFY(button);
    QTest::mouseClick(button, Qt::LeftButton);  // returns when the dialog is closed
    poll.stop();
    QVERIFY2(title.contains(QStringLiteral("Street")), qPrintable(title));
    QVERIFY(project_.currentSite()->site.geo.has_value());
    QCOMPARE(project_.currentSite()->site.geo->origin_lat_deg, 51.2194);
    QCOMPARE(project_.currentSite()->site.geo->rotation_deg, 30.0);
    QVERIFY(ProjectFile::open(project_.filePath().toStdString()).load().find_site("Street")->site.geo.has_value());
    QTest::mouseClick(page_->findChild<QToolButton*>(QStringLiteral("undoButton")), Qt::LeftButton);
    QVERIFY(!project_.currentSite()->site.geo);
    project_.setCurrentSiteIndex(project_.siteNames().indexOf(QStringLiteral("House")));
  }

  void drawARoomMarkAnObstacleAndUndo() {
    const size_t rooms0 = project_.currentSite()->site.rooms.size();
    const size_t obstacles0 = project_.currentSite()->site.obstacles.size();
    page_->tools()->setTool(Tool::Room);
    auto* name = page_->findChild<QLineEdit*>(QStringLiteral("roomName"));
    name->setText(QStringLiteral("Porch"));
    const QList<QPointF> corners = {{1.0, 1.0}, {3.0, 1.0}, {3.0, 4.0}, {1.0, 4.0}};
    page_->view()->fitSite();
    for (const QPointF& c : corners) QTest::mouseClick(page_->view()->viewport(), Qt::LeftButton, {}, viewPoint(c));
    QCOMPARE(page_->tools()->pendingPoints(), 4);
    QTest::mouseClick(page_->findChild<QPushButton*>(QStringLiteral("finishRoomButton")), Qt::LeftButton);
    QCOMPARE(project_.currentSite()->site.rooms.size(), rooms0 + 1);
    const Room& porch = project_.currentSite()->site.rooms.back();
    QCOMPARE(porch.name, std::string("Porch"));
    QCOMPARE(porch.outline.size(), size_t(4));
    const double area = polygon_area(porch.outline);
    QVERIFY2(std::abs(area - 6.0) < 0.3, qPrintable(QString::number(area)));  // 2 m x 3 m, clicked

    // A wardrobe over a surveyed cell: that cell is then slashed and left out of the map.
    const Fingerprint& fp = project_.currentSite()->fingerprints[20];
    const QPointF centre(fp.position.x, fp.position.y);
    const double c = project_.currentSite()->site.grid_cell_m;
    page_->tools()->setTool(Tool::Obstacle);
    QTest::mouseClick(page_->view()->viewport(), Qt::LeftButton, {}, viewPoint(centre - QPointF(0.4 * c, 0.4 * c)));
    QTest::mouseClick(page_->view()->viewport(), Qt::LeftButton, {}, viewPoint(centre + QPointF(0.4 * c, 0.4 * c)));
    QCOMPARE(project_.currentSite()->site.obstacles.size(), obstacles0 + 1);
    QVERIFY(project_.currentSite()->site.in_obstacle(fp.position));
    QVERIFY(std::isnan(page_->heatmapModel()->valueAt(centre)));
    bool slashed = false;
    for (const QRectF& r : page_->floorPlanModel()->unsurveyedCells()) slashed |= r.contains(centre);
    QVERIFY(slashed);
    page_->tools()->setTool(Tool::Pan);
    grab(page_.get(), "floor_plan_page.png");

    // Undo from the page's own button: the obstacle goes, then the room.
    auto* undo = page_->findChild<QToolButton*>(QStringLiteral("undoButton"));
    QVERIFY(undo && undo->isEnabled());
    QTest::mouseClick(undo, Qt::LeftButton);
    QCOMPARE(project_.currentSite()->site.obstacles.size(), obstacles0);
    QVERIFY(std::isfinite(page_->heatmapModel()->valueAt(centre)));
    QTest::mouseClick(undo, Qt::LeftButton);
    QCOMPARE(project_.currentSite()->site.rooms.size(), rooms0);
    // And the file holds what memory holds.
    const Project onDisk = ProjectFile::open(project_.filePath().toStdString()).load();
    QCOMPARE(onDisk.sites[0].site.rooms.size(), rooms0);
    QCOMPARE(onDisk.sites[0].site.obstacles.size(), obstacles0);
  }

  void differenceMapAndExport() {
    Project p = testing::demoProject();
    SiteData moved = p.sites[0];
    moved.site.name = "House (speaker moved)";
    for (auto& fp : moved.fingerprints) {
      // The speaker moved to (5, 5) in the living room: the four cells around it change.
      const double d = std::hypot(fp.position.x - 5.0, fp.position.y - 5.0);
      fp.mean[static_cast<int>(Component::F)] += d < 1.0 ? 8.0 : 0.2;
    }
    p.sites.push_back(moved);
    project_.setProject(p);
    project_.setCurrentSiteIndex(static_cast<int>(p.sites.size()) - 1);
    auto* compare = page_->findChild<QComboBox*>(QStringLiteral("compareSelector"));
    // None and the other surveys of this floor: the house and its re-survey, not the street (whose
    // frame also starts at (0, 0), so a difference map against it looked plausible).
    QCOMPARE(compare->count(), 3);
    QVERIFY(compare->findText(QStringLiteral("House (re-survey)")) > 0);
    QCOMPARE(compare->findText(QStringLiteral("Street")), -1);
    page_->heatmapModel()->setCompareSite(static_cast<int>(project_.siteNames().indexOf(QStringLiteral("Street"))));
    QVERIFY(!page_->heatmapModel()->isDifference());  // refused by the model too
    compare->setCurrentIndex(compare->findText(QStringLiteral("House")));
    QVERIFY(page_->heatmapModel()->isDifference());
    QCOMPARE(page_->heatmapModel()->changedCells().size(), 4);
    QVERIFY(page_->findChild<QLabel*>(QStringLiteral("differenceSummary"))->text().contains(QStringLiteral("changed")));
    QVERIFY(page_->legend()->title().startsWith(QStringLiteral("\u0394")));
    grab(page_.get(), "heatmap_difference.png");

    compare->setCurrentIndex(0);
    QVERIFY(!page_->heatmapModel()->isDifference());
    const QString png = dir_.filePath(QStringLiteral("export.png"));
    QString error;
    QVERIFY2(page_->exportPng(png, &error), qPrintable(error));
    const QImage exported(png);
    QVERIFY(exported.width() > page_->view()->viewport()->width());  // map plus legend
    QVERIFY(exported.height() > page_->view()->viewport()->height());
    QVERIFY(exported.save(QDir(QStringLiteral(LODESTONE_SCREENSHOT_DIR)).filePath(QStringLiteral("heatmap_export.png"))));
    QVERIFY(!page_->exportPng(QStringLiteral("/nonexistent-dir/x.png"), &error));
    QVERIFY(error.contains(QStringLiteral("could not be written")));
  }

  void statisticsPageShowsEverySite() {
    app::StatisticsPage stats(&project_);
    stats.resize(900, 520);
    stats.show();
    QVERIFY(QTest::qWaitForWindowExposed(&stats));
    QCOMPARE(stats.model()->columnCount(), project_.siteCount());
    QCOMPARE(stats.table()->model()->headerData(project_.siteCount() - 1, Qt::Horizontal).toString(),
             QStringLiteral("House (speaker moved)"));
    grab(&stats, "statistics_page.png");
  }

  void gaussianProcessChangeMapCirclesTheMovedCabinet() {
    // The demo's re-survey of the house after one cabinet moved: the GP difference circles the
    // cabinet's old and new places and nothing else.
    project_.setProject(testing::demoProject());
    const int resurvey = project_.siteNames().indexOf(QStringLiteral("House (re-survey)"));
    QVERIFY(resurvey >= 0);
    project_.setCurrentSiteIndex(resurvey);
    auto* mode = page_->findChild<QComboBox*>(QStringLiteral("modeSelector"));
    mode->setCurrentIndex(mode->findText(QStringLiteral("Gaussian process")));
    auto* compare = page_->findChild<QComboBox*>(QStringLiteral("compareSelector"));
    compare->setCurrentIndex(compare->findText(QStringLiteral("House")));
    models::HeatmapModel* heat = page_->heatmapModel();
    QVERIFY2(heat->isDifference() && heat->hasData(), qPrintable(heat->errorString()));
    const auto move = demo_cabinet_move();
    const QPointF was(move.old_dipole.position.x, move.old_dipole.position.y);
    const QPointF now(move.new_dipole.position.x, move.new_dipole.position.y);
    auto dist = [](const QPointF& a, const QPointF& b) { return std::hypot(a.x() - b.x(), a.y() - b.y()); };
    bool nearOld = false, nearNew = false;
    for (const auto& r : heat->changeRegions()) {
      const double dOld = dist(r.centre, was), dNew = dist(r.centre, now);
      QVERIFY2(std::min(dOld, dNew) < 2.0, qPrintable(QStringLiteral("a region at (%1, %2)").arg(r.centre.x()).arg(r.centre.y())));
      nearOld |= dOld < 2.0;
      nearNew |= dNew < 2.0;
    }
    QVERIFY(nearOld && nearNew);
    QVERIFY(page_->findChild<QLabel*>(QStringLiteral("differenceSummary"))->text().contains(QStringLiteral("region")));
    QVERIFY(!page_->findChild<QDoubleSpinBox*>(QStringLiteral("changeThreshold"))->isEnabled());
    grab(page_.get(), "heatmap_gp_changes.png");
    // The uncertainty view of the same survey has its own legend, in uT from 0.
    compare->setCurrentIndex(0);
    mode->setCurrentIndex(mode->findText(QStringLiteral("Gaussian process: uncertainty (sd)")));
    QVERIFY(heat->isUncertainty());
    QVERIFY(page_->legend()->title().startsWith(QStringLiteral("sd of F")));
    grab(page_.get(), "heatmap_gp_sd.png");
    mode->setCurrentIndex(mode->findText(QStringLiteral("Cells")));
    QVERIFY(!heat->isUncertainty());
  }

 private:
  QPoint viewPoint(const QPointF& site) const {
    return page_->view()->mapFromScene(app::FloorPlanView::toScene(site));
  }
  // Room names sit on white plates over the map; their pixels are not the cell's.
  bool nearLabel(const QPointF& site) const {
    for (const auto& room : page_->floorPlanModel()->rooms())
      if (std::abs(site.x() - room.labelPosition.x()) < 2.0 && std::abs(site.y() - room.labelPosition.y()) < 0.7)
        return true;
    return false;
  }
  static void grab(QWidget* w, const char* name) {
    QTest::qWait(30);  // let pending layout requests settle
    const QString path = QDir(QStringLiteral(LODESTONE_SCREENSHOT_DIR)).filePath(QString::fromLatin1(name));
    QVERIFY2(w->grab().save(path), qPrintable(path));
  }

  QTemporaryDir dir_;
  models::ProjectModel project_;
  std::unique_ptr<app::FloorPlanPage> page_;
};

QTEST_MAIN(TestFloorPlanPage)
#include "test_floor_plan_page.moc"
