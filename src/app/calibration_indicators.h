// The calibration page's indicators, drawn from wizard data: the coverage map (sphere regions on an
// equal-area map, or a circle's sectors, filled as samples arrive) and the four metric traffic lights.
#pragma once

#include <array>

#include <QWidget>

#include "calibration_plots.h"
#include "calibration_wizard.h"

namespace lodestone::app {

class CalibrationCoverageView : public QWidget {
  Q_OBJECT

 public:
  explicit CalibrationCoverageView(QWidget* parent = nullptr);
  void setCoverage(models::CoverageMap map);
  const models::CoverageMap& coverage() const { return map_; }
  QSize sizeHint() const override { return {320, 200}; }

 protected:
  void paintEvent(QPaintEvent* event) override;

 private:
  models::CoverageMap map_;
};

class CalibrationLightsView : public QWidget {
  Q_OBJECT

 public:
  explicit CalibrationLightsView(QWidget* parent = nullptr);
  void setLights(const std::array<models::MetricLight, 4>& lights, bool accepted);
  const std::array<models::MetricLight, 4>& lights() const { return lights_; }
  QSize sizeHint() const override;

 protected:
  void paintEvent(QPaintEvent* event) override;

 private:
  std::array<models::MetricLight, 4> lights_;
  bool accepted_ = false;
};

}  // namespace lodestone::app
