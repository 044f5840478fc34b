// The Localize page in the main window on the demo project, offscreen: it starts the simulator on
// first show, draws the estimate, truth, trail, ellipse and best cells where the model says, follows
// a click with the standing simulator, localizes a replayed walk within a bound, warns off the map.
#include <cmath>

#include <QDir>
#include <QGraphicsEllipseItem>
#include <QGraphicsPathItem>
#include <QGraphicsPixmapItem>
#include <QSignalSpy>
#include <QLabel>
#include <QtTest>

#include "field/colormap.h"
#include "floor_plan_view.h"
#include "live_localization_model.h"
#include "localize_page.h"
#include "localize_readout.h"
#include "main_window.h"
#include "posterior_layer.h"
#include "project_model.h"
#include "replay_source.h"
#include "simulated_source.h"
#include "source_manager.h"

using namespace lodestone;
using app::FloorPlanView;
using app::LocalizePage;

namespace {
bool near(const QPointF& a, const QPointF& b, double tol = 1e-9) { return QLineF(a, b).length() <= tol; }
}  // namespace

class TestLocalizePage : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() {
    project_.loadDemo();
    window_ = std::make_unique<app::MainWindow>(&project_);
    window_->resize(1280, 800);
    window_->show();
    QVERIFY(QTest::qWaitForWindowExposed(window_.get()));
    QDir().mkpath(QStringLiteral(LODESTONE_SCREENSHOT_DIR));
    page_ = window_->localizePage();
    QVERIFY(page_);
  }

  void startsWalkingTheDemoWhenFirstShown() {
    QVERIFY(!page_->running());  // building the window must not start anything
    window_->showPage(page_);
    QVERIFY(page_->running());
    QCOMPARE(page_->activeSource(), static_cast<sensors::SampleSource*>(page_->simulator()));
    QVERIFY(page_->simulator()->walking());
    page_->stop();
    QVERIFY(!page_->running());
  }

  void saysPlainlyThatSingleReadingsAreAmbiguous() {
    auto* note = page_->findChild<QLabel*>(QStringLiteral("singleReadingNote"));
    QVERIFY(note);
    QVERIFY(note->isVisible());
    QVERIFY2(note->text().contains(QStringLiteral("Many places share the same field")), qPrintable(note->text()));
    QVERIFY(note->text().contains(QStringLiteral("track")));
  }

  void simulatorDrivesTheDrawing() {
    QVERIFY(page_->selectSource(LocalizePage::SourceKind::SimulatorWalk, 0));
    page_->start();
    page_->simulator()->stop();  // ticks below, by hand, for a deterministic stream
    auto* model = page_->model();
    model->reset();
    for (int i = 0; i < 250; ++i) page_->simulator()->tick();  // 25 s of the tour at 10 Hz
    model->flush();
    const models::LiveSnapshot& s = model->snapshot();
    QVERIFY(s.valid && s.truth);
    QCOMPARE(model->activeSet(), ComponentSet::XYZ);  // the simulator declares its fixed heading
    const app::PosteriorLayer* layer = page_->layer();
    QVERIFY(layer->estimateMarker()->isVisible());
    QVERIFY(near(layer->estimateMarker()->pos(), FloorPlanView::toScene(s.position)));
    QVERIFY(near(layer->truthMarker()->pos(), FloorPlanView::toScene(*s.truth)));
    QVERIFY(near(layer->ellipseItem()->pos(), FloorPlanView::toScene(s.position)));
    QVERIFY(std::abs(layer->ellipseItem()->rect().width() - 2 * s.ellipse.semiMajor) < 1e-9);
    // The marker is inside the visible viewport at the fitted zoom.
    const QPoint onScreen = page_->view()->mapFromScene(layer->estimateMarker()->pos());
    QVERIFY(page_->view()->viewport()->rect().contains(onScreen));
    checkTrail(*model, *layer);
    // One rectangle (5 path elements) per best cell, the first around the MAP cell.
    QCOMPARE(layer->kBestItem()->path().elementCount(), 5 * static_cast<int>(s.kBest.size()));
    QVERIFY(layer->kBestItem()->path().boundingRect().contains(FloorPlanView::toScene(s.mapPosition)));
    // The posterior cell of the MAP fingerprint has viridis of its log10 weight.
    const QGraphicsPixmapItem* post = layer->posteriorItem();
    QVERIFY(post->isVisible());
    const QImage img = post->pixmap().toImage();
    const QPointF px = post->mapFromScene(FloorPlanView::toScene(s.mapPosition));
    const QColor got = img.pixelColor(static_cast<int>(px.x()), static_cast<int>(px.y()));
    const double lw = std::log10(model->weights()[static_cast<size_t>(s.mapIndex)]);
    const Rgba want = viridis((lw - models::LiveLocalizationModel::posteriorLog10Min()) /
                              (models::LiveLocalizationModel::posteriorLog10Max() - models::LiveLocalizationModel::posteriorLog10Min()));
    QVERIFY2(std::abs(got.red() - want.r) <= 3 && std::abs(got.green() - want.g) <= 3 && std::abs(got.blue() - want.b) <= 3,
             qPrintable(got.name()));
    qInfo("simulator, X'Y'Z', 250 samples: error now %.2f m, mean %.2f m", s.error, s.meanError);
    QVERIFY(s.meanError < 3.6);  // measured 2.98 m: one sample at a time, globally (see the replay)
    grab(page_, "localize.png");
  }

  void standingSimulatorFollowsAClick() {
    QVERIFY(page_->selectSource(LocalizePage::SourceKind::SimulatorStand));
    const QPointF site(9.5, 11.5);
    FloorPlanView* view = page_->view();
    QTest::mouseClick(view->viewport(), Qt::LeftButton, {}, view->mapFromScene(FloorPlanView::toScene(site)));
    QVERIFY(page_->running());
    page_->simulator()->stop();
    const lodestone::Point2 at = page_->simulator()->position();
    QVERIFY2(std::hypot(at.x - site.x(), at.y - site.y()) < 2.0 / view->pixelsPerMetre(), "placed under the click");
    for (int i = 0; i < 20; ++i) page_->simulator()->tick();
    page_->model()->flush();
    QVERIFY(near(page_->layer()->truthMarker()->pos(), FloorPlanView::toScene(QPointF(at.x, at.y))));
  }

  void activeSensorOfTheSensorPageIsLocalized() {
    // The device the Sensor page connected (here the simulator standing on a fingerprint) reaches
    // the model through SourceManager; stopping the page does not stop the shared sensor.
    models::SourceManager* sensors = window_->sources();
    QVERIFY(sensors);
    auto sim = std::make_unique<sensors::SimulatedSource>();
    auto* device = sim.get();
    const Fingerprint& fp = project_.currentSite()->fingerprints[40];
    device->setPosition(fp.position);
    sensors->setSource(std::move(sim));
    QVERIFY(page_->selectSource(LocalizePage::SourceKind::ActiveSensor));
    page_->start();
    QVERIFY(page_->running());
    QCOMPARE(sensors->state(), sensors::SampleSource::State::Streaming);
    device->stop();  // ticks below, by hand
    page_->model()->reset();
    RawSample last;
    QObject::connect(device, &sensors::SampleSource::sampleReceived, this, [&](const RawSample& r) { last = r; });
    for (int i = 0; i < 25; ++i) device->tick();
    page_->model()->flush();
    const models::LiveSnapshot& snap = page_->model()->snapshot();
    QVERIFY(snap.valid);
    QCOMPARE(snap.samples, qint64(25));
    // No calibration is stored for this sensor: the model saw the reading as the device sent it.
    QVERIFY(std::abs(snap.reading[static_cast<size_t>(Component::F)] - last.mag.norm()) < 1e-9);
    QVERIFY(!snap.truth.has_value());           // a real device claims no ground truth
    device->start();
    page_->stop();
    QVERIFY(!page_->running());
    QCOMPARE(sensors->state(), sensors::SampleSource::State::Streaming);
    sensors->setSource(nullptr);
  }

  void replayedWalkIsLocalizedOnThePage() {
    QVERIFY(page_->selectSource(LocalizePage::SourceKind::Replay, 0));
    page_->start();
    QVERIFY(page_->replay());
    page_->replay()->setSpeed(0.0);  // as fast as the event loop allows
    QSignalSpy done(page_->replay(), &sensors::ReplaySource::finished);
    QVERIFY(done.wait(20000));
    auto* model = page_->model();
    model->flush();
    const models::LiveSnapshot& s = model->snapshot();
    QCOMPARE(model->activeSet(), ComponentSet::HZ);  // a replayed walk faced where it went
    const Walk& walk = project_.currentSite()->walks[0];
    QCOMPARE(s.errorCount, static_cast<qint64>(walk.samples.size()));
    double centroid = 0;  // the baseline a broken likelihood would not beat
    Point2 c{0, 0};
    const auto& fps = project_.currentSite()->fingerprints;
    for (const auto& fp : fps) c = {c.x + fp.position.x / fps.size(), c.y + fp.position.y / fps.size()};
    for (size_t i = 0; i < walk.samples.size(); ++i) centroid += distance(*walk.position_of_sample(i), c);
    centroid /= static_cast<double>(walk.samples.size());
    qInfo("replay of %s on the page, H,Z: mean error %.2f m (centroid guess %.2f m)", walk.name.c_str(), s.meanError, centroid);
    // As in the model test: a reading-blind posterior gives the centroid guess exactly; Algorithm 1
    // one sample at a time measured 3.39 m here (lodestone-cli localize agrees).
    QVERIFY(s.meanError < 0.95 * centroid);
    QVERIFY(s.meanError < 3.6);
    QVERIFY(page_->readout()->errorText().contains(QString::number(s.meanError, 'f', 2)));
    checkTrail(*model, *page_->layer());
    QVERIFY(page_->readout()->warningText().isEmpty());
    grab(page_, "localize_replay.png");
  }

  void offMapReadingIsWarned() {
    QVERIFY(page_->selectSource(LocalizePage::SourceKind::SimulatorStand));
    page_->placeSimulator(QPointF(4.5, 4.5));
    page_->simulator()->stop();
    RawSample last;
    auto conn = connect(page_->simulator(), &sensors::SampleSource::sampleReceived, this,
                        [&](const RawSample& s) { last = s; });
    page_->simulator()->tick();
    disconnect(conn);
    for (int i = 1; i <= 10; ++i) {  // a 60 uT hard-iron offset for a second
      RawSample s = last;
      s.t += 0.1 * i;
      s.mag += Vec3(60, 0, 0);
      page_->model()->processSample(s);
    }
    page_->model()->flush();
    QVERIFY(page_->model()->snapshot().offMap);
    QVERIFY(page_->readout()->warningText().contains(QStringLiteral("Off the map")));
    grab(page_, "localize_offmap.png");
  }

  void cleanupTestCase() {
    page_->stop();
    window_.reset();
  }

 private:
  // The drawn trail is the model's trail, point by point, in scene coordinates.
  static void checkTrail(const models::LiveLocalizationModel& model, const app::PosteriorLayer& layer) {
    const QList<QPointF> trail = model.trail();
    const QPainterPath path = layer.trailItem()->path();
    QCOMPARE(path.elementCount(), static_cast<int>(trail.size()));
    QVERIFY(trail.size() > 10);
    for (int i = 0; i < trail.size(); ++i) QVERIFY(near(path.elementAt(i), FloorPlanView::toScene(trail[i])));
    QVERIFY(near(trail.last(), model.snapshot().position));
  }

  static void grab(QWidget* w, const char* name) {
    const QString path = QDir(QStringLiteral(LODESTONE_SCREENSHOT_DIR)).filePath(QString::fromLatin1(name));
    QVERIFY2(w->grab().save(path), qPrintable(path));
  }

  models::ProjectModel project_;
  std::unique_ptr<app::MainWindow> window_;
  LocalizePage* page_ = nullptr;
};

QTEST_MAIN(TestLocalizePage)
#include "test_localize_page.moc"
