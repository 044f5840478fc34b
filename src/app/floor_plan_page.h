// FloorPlanPage: the site's floor plan with the fingerprint heatmap (component, cells or IDW,
// range, reversed ramp), its colour legend, a hover read-out and the fingerprint table.
#pragma once

#include <QImage>
#include <QWidget>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QSlider;
class QSortFilterProxyModel;
class QTableView;

namespace lodestone::models {
class FingerprintTableModel;
class FloorPlanModel;
class HeatmapModel;
class ProjectModel;
}  // namespace lodestone::models

namespace lodestone::app {

class ColorLegend;
class FloorPlanTools;
class FloorPlanView;

class FloorPlanPage : public QWidget {
  Q_OBJECT

 public:
  explicit FloorPlanPage(models::ProjectModel* project, QWidget* parent = nullptr);

  FloorPlanView* view() const { return view_; }
  ColorLegend* legend() const { return legend_; }
  models::HeatmapModel* heatmapModel() const { return heatmap_; }
  models::FloorPlanModel* floorPlanModel() const { return plan_; }
  models::FingerprintTableModel* fingerprintModel() const { return fingerprints_; }
  FloorPlanTools* tools() const { return tools_; }
  // The picture "Export PNG" writes: plan, map, legend, scale bar and a title.
  QImage exportImage() const;
  bool exportPng(const QString& path, QString* error = nullptr) const;

 private:
  QWidget* buildControls();
  QWidget* buildMapControls();
  void updateCompareList();
  void showViewMenu(const QPoint& pos);
  QString exportTitle() const;
  void syncFromModel();        // heatmap settings -> controls and legend
  void updateComponentList();  // greys out components the site does not have
  void showHover(const QPointF& site);
  void selectFingerprint();

  models::ProjectModel* project_;
  models::FloorPlanModel* plan_;
  models::HeatmapModel* heatmap_;
  models::FingerprintTableModel* fingerprints_;
  QSortFilterProxyModel* sorted_;
  FloorPlanView* view_;
  ColorLegend* legend_;
  QTableView* table_;
  QComboBox* component_;
  QComboBox* mode_;
  QCheckBox* autoRange_;
  QDoubleSpinBox* min_;
  QDoubleSpinBox* max_;
  QCheckBox* reversed_;
  QLabel* readout_;
  FloorPlanTools* tools_;
  QCheckBox* points_;
  QSlider* mapOpacity_;
  QComboBox* compare_;
  QDoubleSpinBox* threshold_;
  QLabel* diffSummary_;
};

}  // namespace lodestone::app
