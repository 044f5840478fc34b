// CalibrationProjectionView: one 2-D projection of the magnetometer samples (XY, XZ or YZ) with
// the fitted circle, drawn from the wizard's ProjectionPlot; in review the corrected samples and
// the corrected circle share the same axes, as the paper's Figures 2-3. It computes nothing.
#pragma once

#include <QWidget>

#include "calibration_plots.h"

namespace lodestone::app {

class CalibrationProjectionView : public QWidget {
  Q_OBJECT

 public:
  explicit CalibrationProjectionView(QWidget* parent = nullptr);

  // showCorrected: also draw the corrected samples and circle (the review's "after").
  void setPlot(models::ProjectionPlot plot, bool showCorrected);
  const models::ProjectionPlot& plot() const { return plot_; }

  QSize sizeHint() const override { return {320, 320}; }
  QSize minimumSizeHint() const override { return {200, 200}; }

 protected:
  void paintEvent(QPaintEvent* event) override;

 private:
  models::ProjectionPlot plot_;
  bool corrected_ = false;
};

}  // namespace lodestone::app
