// RoutesPage: a recorded walk estimated point by point (the paper's Table XI): the true route (blue)
// and the estimated route (green) of a chosen column over the floor plan and F map (Figure 16),
// Table XI for the walk, and the component along the route against the fingerprint at the same
// positions with their correlation (Figure 15). A view over models::RouteModel.
#pragma once

#include <QWidget>

QT_BEGIN_NAMESPACE
class QComboBox;
class QDoubleSpinBox;
class QGraphicsPathItem;
class QLabel;
class QLineSeries;
class QTableView;
class QValueAxis;
class QChartView;
QT_END_NAMESPACE

namespace lodestone::models {
class FloorPlanModel;
class HeatmapModel;
class ProjectModel;
class RouteModel;
}  // namespace lodestone::models

namespace lodestone::app {

class FloorPlanView;

class RoutesPage : public QWidget {
  Q_OBJECT

 public:
  explicit RoutesPage(models::ProjectModel* project, QWidget* parent = nullptr);

  models::RouteModel* model() const { return model_; }
  FloorPlanView* view() const { return view_; }
  QTableView* table() const { return table_; }
  const QGraphicsPathItem* truthItem() const { return truth_; }
  const QGraphicsPathItem* estimateItem() const { return estimate_; }
  const QLineSeries* routeSeries() const { return routeLine_; }
  const QLineSeries* fingerprintSeries() const { return fingerprintLine_; }
  QString correlationText() const;
  int shownColumn() const;             // RouteModel column drawn on the map
  void showColumn(int column);
  void showComponent(int componentIndex);  // index into lodestone::Component

 private:
  void refresh();     // model -> combos, map overlay, chart, labels
  void drawRoute();
  void drawProfile();

  models::ProjectModel* project_;
  models::RouteModel* model_;
  models::FloorPlanModel* plan_;
  models::HeatmapModel* heatmap_;
  FloorPlanView* view_;
  QGraphicsPathItem* truth_;
  QGraphicsPathItem* estimate_;
  QTableView* table_;
  QChartView* chart_;
  QLineSeries* routeLine_;
  QLineSeries* fingerprintLine_;
  QValueAxis* x_;
  QValueAxis* y_;
  QComboBox* walk_;
  QComboBox* column_;
  QComboBox* component_;
  QDoubleSpinBox* sigma_;
  QLabel* correlation_;
  QLabel* status_;
};

}  // namespace lodestone::app
