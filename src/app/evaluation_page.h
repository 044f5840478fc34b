// EvaluationPage: how well the site's fingerprints localize (the paper's Tables IX-X and
// Figures 13-14) under a chosen protocol, room knowledge and sigma, next to how much the field
// varies over the site (Tables VII-VIII).
#pragma once

#include <QWidget>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QTableView;

namespace lodestone::models {
class EvaluationModel;
class FieldStatisticsModel;
class ProjectModel;
}  // namespace lodestone::models

namespace lodestone::app {

class ErrorCdfChart;

class EvaluationPage : public QWidget {
  Q_OBJECT

 public:
  explicit EvaluationPage(models::ProjectModel* project, QWidget* parent = nullptr);

  models::EvaluationModel* evaluationModel() const { return evaluation_; }
  models::FieldStatisticsModel* statisticsModel() const { return statistics_; }
  QTableView* resultsTable() const { return results_; }
  QTableView* statisticsTable() const { return statsTable_; }
  ErrorCdfChart* chart() const { return chart_; }

 private:
  QWidget* buildControls();
  void showResults();  // model -> chart, status line, control states

  models::EvaluationModel* evaluation_;
  models::FieldStatisticsModel* statistics_;
  QTableView* results_;
  QTableView* statsTable_;
  ErrorCdfChart* chart_;
  QComboBox* protocol_;
  QCheckBox* roomKnown_;
  QDoubleSpinBox* sigma_;
  QLabel* status_;
};

}  // namespace lodestone::app
