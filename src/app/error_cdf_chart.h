// ErrorCdfChart: the empirical CDF of localization errors, one line per component set (the paper's
// Figures 13-14). Series are created once and refilled with one replace() each; no animation.
#pragma once

#include <QList>
#include <QPointF>
#include <QString>
#include <QtCharts/QChartView>

QT_BEGIN_NAMESPACE
class QLineSeries;
class QValueAxis;
QT_END_NAMESPACE

namespace lodestone::app {

class ErrorCdfChart : public QChartView {
  Q_OBJECT

 public:
  explicit ErrorCdfChart(int curveCount, QWidget* parent = nullptr);

  // curves[i] are (error [m], share [%]) points; names label the legend.
  void setCurves(const QList<QList<QPointF>>& curves, const QStringList& names);
  int curveCount() const { return static_cast<int>(series_.size()); }
  const QLineSeries* series(int i) const { return series_.value(i); }

 private:
  QList<QLineSeries*> series_;
  QValueAxis* x_;
  QValueAxis* y_;
};

}  // namespace lodestone::app
