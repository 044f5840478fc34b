// SensorLiveView: the Sensor page's live view over a SensorMonitorModel: the current X', Y', Z',
// F and H' in large digits, a time series of X', Y', Z', one of F, and a scatter of X' against Y'
// (a hard-iron offset shows as a circle off the origin when the sensor is turned). Every series is
// created once and refreshed with one bulk replace() when the model refreshes (<= 25 Hz), with
// fixed axes and no animation, as Qt Charts needs to keep up.
#pragma once

#include <array>

#include <QWidget>

class QLabel;
class QLineSeries;
class QScatterSeries;
class QValueAxis;
class QChartView;

namespace lodestone::models {
class SensorMonitorModel;
}

namespace lodestone::app {

class SensorLiveView : public QWidget {
  Q_OBJECT

 public:
  explicit SensorLiveView(models::SensorMonitorModel* monitor, QWidget* parent = nullptr);

  // For tests: how many points each chart series holds now, and how often the charts were redrawn.
  int seriesPointCount(int series) const;
  int scatterPointCount() const;
  quint64 redraws() const { return redraws_; }
  QString currentText(int component) const;  // the readout of Component `component`

 private:
  void redraw();

  models::SensorMonitorModel* monitor_;
  std::array<QLabel*, 5> values_{};  // X', Y', Z', F, H'
  std::array<QLineSeries*, 4> lines_{};
  QScatterSeries* scatter_ = nullptr;
  QValueAxis* tAxis_ = nullptr;
  QValueAxis* cAxis_ = nullptr;
  QValueAxis* ftAxis_ = nullptr;
  QValueAxis* fAxis_ = nullptr;
  QValueAxis* sxAxis_ = nullptr;
  QValueAxis* syAxis_ = nullptr;
  QChartView* components_ = nullptr;
  QChartView* field_ = nullptr;
  QChartView* scatterView_ = nullptr;
  quint64 redraws_ = 0;
};

}  // namespace lodestone::app
