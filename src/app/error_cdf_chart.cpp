// ErrorCdfChart: fixed axes (0-100 %, 0 to the largest error rounded up) so the curves of
// different settings compare at a glance; colours follow the paper (green 1, blue 2, red 3 sets).
#include "error_cdf_chart.h"

#include <cmath>

#include <QtCharts/QChart>
#include <QtCharts/QLegend>
#include <QtCharts/QLineSeries>
#include <QtCharts/QValueAxis>

namespace lodestone::app {

namespace {
const QList<QColor> kColours = {QColor(0, 150, 60), QColor(30, 90, 200), QColor(210, 40, 40)};
const QList<Qt::PenStyle> kStyles = {Qt::SolidLine, Qt::DashLine, Qt::SolidLine};
}  // namespace

ErrorCdfChart::ErrorCdfChart(int curveCount, QWidget* parent) : QChartView(parent) {
  auto* chart = new QChart;
  chart->setAnimationOptions(QChart::NoAnimation);
  chart->setTitle(tr("Cumulative distribution of the localization error"));
  chart->legend()->setAlignment(Qt::AlignBottom);
  chart->setMargins(QMargins(4, 4, 4, 4));
  x_ = new QValueAxis;
  x_->setTitleText(tr("Error [m]"));
  x_->setLabelFormat(QStringLiteral("%.0f"));
  x_->setRange(0, 10);
  y_ = new QValueAxis;
  y_->setTitleText(tr("Test positions [%]"));
  y_->setLabelFormat(QStringLiteral("%.0f"));
  y_->setRange(0, 100);
  y_->setTickCount(6);
  chart->addAxis(x_, Qt::AlignBottom);
  chart->addAxis(y_, Qt::AlignLeft);
  for (int i = 0; i < curveCount; ++i) {
    auto* s = new QLineSeries(chart);
    QPen pen(kColours.value(i % kColours.size()), 2.0, kStyles.value(i % kStyles.size()));
    s->setPen(pen);
    chart->addSeries(s);
    s->attachAxis(x_);
    s->attachAxis(y_);
    series_ << s;
  }
  setChart(chart);
  setRenderHint(QPainter::Antialiasing);
  setMinimumSize(320, 240);
}

void ErrorCdfChart::setCurves(const QList<QList<QPointF>>& curves, const QStringList& names) {
  double maxX = 0.0;
  for (int i = 0; i < series_.size(); ++i) {
    const QList<QPointF> pts = curves.value(i);
    series_[i]->replace(pts);
    series_[i]->setName(names.value(i));
    for (const QPointF& p : pts) maxX = std::max(maxX, p.x());
  }
  // Whole metres, at least 1, with a 1-2-5 tick step giving at most ten intervals.
  const double top = std::max(1.0, std::ceil(maxX));
  double step = 1.0;
  for (double s : {2.0, 5.0, 10.0, 20.0, 50.0, 100.0})
    if (top / step > 10.0) step = s;
  const double range = std::ceil(top / step) * step;
  x_->setRange(0.0, range);
  x_->setTickCount(static_cast<int>(std::lround(range / step)) + 1);
}

}  // namespace lodestone::app
