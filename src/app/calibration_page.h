// CalibrationPage: the calibration wizard's view. A step indicator, the three live projections
// (XY, XZ, YZ) with the fitted circle, the coverage map, the four metrics as traffic lights and the
// hint; in review the before/after circles, offset, matrix and residuals; Save, Send and Cancel.
// Every number comes from models::CalibrationWizard; the page only shows it and forwards clicks.
#pragma once

#include <array>

#include <QTimer>
#include <QWidget>

class QCheckBox;
class QLabel;
class QPushButton;

namespace lodestone::models {
class CalibrationWizard;
class ProjectModel;
class SourceManager;
}  // namespace lodestone::models

namespace lodestone::app {

class CalibrationCoverageView;
class CalibrationLightsView;
class CalibrationProjectionView;

class CalibrationPage : public QWidget {
  Q_OBJECT

 public:
  CalibrationPage(models::ProjectModel* project, models::SourceManager* sources, QWidget* parent = nullptr);

  models::CalibrationWizard* wizard() const { return wizard_; }

 private:
  void refresh();
  void scheduleRefresh();  // coalesces per-sample changes to ~20 Hz
  void refreshReview();
  QPushButton* button(const QString& text, const char* name);

  models::CalibrationWizard* wizard_;
  std::array<QLabel*, 5> steps_{};
  std::array<CalibrationProjectionView*, 3> projections_{};
  CalibrationCoverageView* coverage_;
  CalibrationLightsView* lights_;
  QLabel* field_;
  QLabel* hint_;
  QLabel* review_;
  QLabel* device_;
  QLabel* error_;
  QCheckBox* headingOnly_;
  QTimer refreshTimer_;
  QPushButton *start_, *rotate_, *finish_, *back_, *save_, *send_, *cancel_;
};

}  // namespace lodestone::app
