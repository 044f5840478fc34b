// SlamPage: geomagnetic RatSLAM live: pick an input (the demo robot, a walk of the
// current site or a walk CSV, with its odometry source; live sensors are explained as unavailable),
// run it step by step or timer-driven, and watch the experience map grow beside the odometry-only
// path (Figure 19), the two matching diagrams (Figure 18), the pose-cell activity and the counters.
#pragma once

#include <optional>

#include <QWidget>

#include "motion/odometry.h"

class QComboBox;
class QLabel;
class QPushButton;
class QTimer;

namespace lodestone::models {
class ProjectModel;
class SlamModel;
class SourceManager;
}  // namespace lodestone::models

namespace lodestone::app {

class SlamMapView;
class SlamMatchChart;
class SlamParamsPanel;

class SlamPage : public QWidget {
  Q_OBJECT

 public:
  SlamPage(models::ProjectModel* project, models::SourceManager* sources, QWidget* parent = nullptr);

  models::SlamModel* model() const { return model_; }
  SlamMapView* mapView() const { return map_; }
  SlamMatchChart* templateChart() const { return templates_; }
  SlamMatchChart* experienceChart() const { return experiences_; }
  SlamParamsPanel* paramsPanel() const { return params_; }
  QLabel* statusLabel() const { return status_; }
  QLabel* poseCellLabel() const { return poseCells_; }

  // Inputs, as the source list offers them. False with the reason in the status line on failure.
  // The demo robot: run < 0 is the 4-lap run, 0-3 the paper's four runs (paper_robot_runs()).
  bool useRobot(int run = -1);
  bool useSiteWalk(int index, lodestone::OdometrySource source);
  bool useWalkFile(const QString& csvPath, std::optional<lodestone::OdometrySource> source = std::nullopt);
  bool exportTo(const QString& dir);
  void refreshNow();  // redraw everything from the model at once (tests, screenshots)

 private:
  void buildSources();
  void onSourceActivated(int index);
  void onOdometryActivated();
  void onExport();
  void scheduleRefresh();
  void applySpeed();
  void updateButtons();
  void setStatus(const QString& text, bool error = false);

  models::ProjectModel* project_;
  models::SourceManager* sources_;
  models::SlamModel* model_;
  QComboBox* source_;
  QComboBox* odometry_;
  QComboBox* speed_;
  QPushButton* start_;
  QPushButton* pause_;
  QPushButton* step_;
  QPushButton* reset_;
  QPushButton* export_;
  SlamParamsPanel* params_;
  QLabel* counters_;
  QLabel* poseCells_;
  QLabel* status_;
  QLabel* pending_;
  SlamMapView* map_;
  SlamMatchChart* templates_;
  SlamMatchChart* experiences_;
  QTimer* refresh_;
  QString walkFile_;  // the CSV last opened, for the odometry combo
};

}  // namespace lodestone::app
