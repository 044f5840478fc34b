// SurveyPage: where the surveyor spends the day. The floor plan with the heatmap of what has been
// captured and the cell states on top; a click on a cell captures it. The side panel shows the
// sensor, the capture in progress (progress bar and a hold-still cue), the survey's progress and
// time left, the map confidence with the next cells to measure (survey guidance from the
// Gaussian-process map), the selected cell (values, note, re-capture, delete), walk mode and undo/redo. Every
// edit is committed to the project file when it happens (ProjectModel).
#pragma once

#include <QWidget>

class QLabel;
class QLineEdit;
class QProgressBar;
class QPushButton;
class QSpinBox;
class QDoubleSpinBox;
class QFrame;

namespace lodestone::models {
class FloorPlanModel;
class HeatmapModel;
class ProjectModel;
class SourceManager;
class SurveyGuidanceModel;
class SurveyModel;
class SurveyWalkModel;
}  // namespace lodestone::models

namespace lodestone::app {

class ColorLegend;
class FloorPlanView;
class SurveyCellLayer;

class SurveyPage : public QWidget {
  Q_OBJECT

 public:
  SurveyPage(models::ProjectModel* project, models::SourceManager* sources, QWidget* parent = nullptr);

  models::SurveyModel* survey() const { return survey_; }
  models::SurveyWalkModel* walks() const { return walks_; }
  models::SurveyGuidanceModel* guidance() const { return guidance_; }
  models::HeatmapModel* heatmap() const { return heatmap_; }
  FloorPlanView* view() const { return view_; }
  SurveyCellLayer* cellLayer() const { return layer_; }

 private:
  QWidget* buildPanel();
  QWidget* buildCaptureBox();
  QWidget* buildCellBox();
  QWidget* buildWalkBox();
  QWidget* buildGuidanceBox();  // survey_page_guidance.cpp
  void updateGuidance();
  void onClicked(const QPointF& site);
  void updateSensor();
  void updateProgress();
  void updateCell();
  void updateWalk();
  void updateLegend();
  void updateFile();
  void showMessage(const QString& text);

  models::ProjectModel* project_;
  models::SourceManager* sources_;
  models::FloorPlanModel* plan_;
  models::HeatmapModel* heatmap_;
  models::SurveyModel* survey_;
  models::SurveyWalkModel* walks_;
  models::SurveyGuidanceModel* guidance_;
  FloorPlanView* view_;
  SurveyCellLayer* layer_;
  ColorLegend* legend_;

  QLabel* sensor_;
  QPushButton* useSim_;
  QSpinBox* samples_;
  QDoubleSpinBox* threshold_;
  QProgressBar* capture_;
  QLabel* holdStill_;
  QPushButton* cancel_;
  QProgressBar* surveyBar_;
  QLabel* progress_;
  QLabel* timeLeft_;
  QFrame* warning_;
  QLabel* warningText_;
  int warnedRow_ = -1;
  int layerWaypoints_ = -1;
  QLabel* cellInfo_;
  QLineEdit* note_;
  QPushButton* recapture_;
  QPushButton* delete_;
  QLabel* walkInfo_;
  QPushButton* walkStart_;
  QPushButton* walkFinish_;
  QPushButton* walkCancel_;
  QPushButton* bin_;
  QProgressBar* confidenceBar_;
  QLabel* confidence_;
  QDoubleSpinBox* targetSd_;
  QPushButton* showNext_;
  QLabel* nextCells_;
  QLabel* file_;
  QLabel* message_;
};

}  // namespace lodestone::app
