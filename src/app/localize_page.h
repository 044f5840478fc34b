// LocalizePage: live localization against the current site's fingerprints: a source
// (simulator walking or standing, replay of a walk), the settings, the plan with the posterior.
#pragma once

#include <vector>

#include <QPointF>
#include <QPointer>
#include <QWidget>

#include "sample_source.h"
#include "survey/geometry.h"

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QPushButton;

namespace lodestone::models {
class FloorPlanModel;
class LiveLocalizationModel;
class ProjectModel;
class SourceManager;
}  // namespace lodestone::models

namespace lodestone::sensors {
class ReplaySource;
class SimulatedSource;
}  // namespace lodestone::sensors

namespace lodestone::app {

class ColorLegend;
class FloorPlanView;
class LocalizeReadout;
class PosteriorLayer;

class LocalizePage : public QWidget {
  Q_OBJECT

 public:
  // ActiveSensor: whatever the Sensor page connected (serial, Bluetooth, BLE, replay, simulator),
  // calibrated by SourceManager; the page listens to it and never stops it (other pages share it).
  enum class SourceKind { SimulatorWalk, SimulatorStand, Replay, ActiveSensor };
  Q_ENUM(SourceKind)

  explicit LocalizePage(models::ProjectModel* project, models::SourceManager* sensors = nullptr,
                        QWidget* parent = nullptr);
  ~LocalizePage() override;

  models::LiveLocalizationModel* model() const { return model_; }
  FloorPlanView* view() const { return view_; }
  PosteriorLayer* layer() const { return layer_; }
  LocalizeReadout* readout() const { return readout_; }
  sensors::SimulatedSource* simulator() const { return sim_; }
  sensors::ReplaySource* replay() const { return replay_; }  // the one last started, or nullptr
  sensors::SampleSource* activeSource() const { return active_; }

  // Picks an entry of the source list (walk: index into the site's walks); false when absent.
  bool selectSource(SourceKind kind, int walk = 0);
  // Starting the live demo the first time the page is shown on the built-in demo project.
  void setAutoStart(bool on) { autoStart_ = on; }
  bool running() const;

 public slots:
  void start();  // (re)starts the selected source from its beginning
  void stop();
  void placeSimulator(const QPointF& site);  // the standing simulator moves there (and starts)

 protected:
  void showEvent(QShowEvent* event) override;

 private:
  QWidget* buildSourceBar();
  QWidget* buildSettingsBar();
  void updateSources();      // the site's walks -> source list
  void updateSensorEntry();  // the active sensor's name in the source list
  bool isSimulator() const;
  void sourceSelected();     // enables speed/rate, declares the orientation
  void syncSettings();       // model -> component reason, room list
  void declareOrientation(bool fixed);  // tells the model, with who vouches for it
  void updateState();        // start/stop buttons and the state line
  SourceKind selectedKind() const;
  int selectedWalk() const;
  bool isDemoProject() const;

  models::ProjectModel* project_;
  models::FloorPlanModel* plan_;
  models::LiveLocalizationModel* model_;
  FloorPlanView* view_;
  PosteriorLayer* layer_;
  LocalizeReadout* readout_;
  ColorLegend* legend_;
  sensors::SimulatedSource* sim_;
  sensors::ReplaySource* replay_ = nullptr;
  QPointer<sensors::SampleSource> active_;
  models::SourceManager* sensors_ = nullptr;
  QMetaObject::Connection sensorLink_;  // SourceManager -> model while the active sensor is used
  QPointF standAt_;
  std::vector<lodestone::Point2> walkPath_;  // the simulated tour, walked again when it ends
  bool autoStart_ = true;
  bool autoStarted_ = false;

  QComboBox* source_;
  QComboBox* speed_;
  QComboBox* rate_;
  QPushButton* start_;
  QPushButton* stop_;
  QLabel* state_;
  QComboBox* components_;
  QComboBox* method_;
  QDoubleSpinBox* sigma_;
  QComboBox* room_;
  QCheckBox* orientation_;
  QLabel* reason_;
  QLabel* hint_;
};

}  // namespace lodestone::app
