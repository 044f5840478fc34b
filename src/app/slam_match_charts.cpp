// The Figure-18 chart: two scatter series on value axes that grow with the run.
#include "slam_match_charts.h"

#include <algorithm>

#include <QtCharts/QChart>
#include <QtCharts/QLegend>
#include <QtCharts/QScatterSeries>
#include <QtCharts/QValueAxis>

namespace lodestone::app {

SlamMatchChart::SlamMatchChart(const QString& title, const QString& idLabel, QWidget* parent)
    : QChartView(parent), title_(title) {
  auto* chart = new QChart();
  chart->setAnimationOptions(QChart::NoAnimation);
  chart->setTitle(title);
  chart->setMargins(QMargins(4, 4, 4, 4));
  points_ = new QScatterSeries(chart);
  points_->setName(tr("matched or new"));
  points_->setMarkerSize(3.5);
  points_->setColor(QColor(30, 90, 200));
  points_->setBorderColor(QColor(30, 90, 200));
  false_ = new QScatterSeries(chart);
  false_->setName(tr("false match (> 1 m apart)"));
  false_->setMarkerShape(QScatterSeries::MarkerShapeRectangle);
  false_->setMarkerSize(6.0);
  false_->setColor(QColor(220, 30, 30));
  false_->setBorderColor(QColor(220, 30, 30));
  chart->addSeries(points_);
  chart->addSeries(false_);
  x_ = new QValueAxis(chart);
  x_->setTitleText(tr("time (s)"));
  x_->setLabelFormat(QStringLiteral("%.0f"));
  y_ = new QValueAxis(chart);
  y_->setTitleText(idLabel);
  y_->setLabelFormat(QStringLiteral("%.0f"));
  chart->addAxis(x_, Qt::AlignBottom);
  chart->addAxis(y_, Qt::AlignLeft);
  for (auto* s : {points_, false_}) {
    s->attachAxis(x_);
    s->attachAxis(y_);
  }
  chart->legend()->setAlignment(Qt::AlignBottom);
  setChart(chart);
  setRenderHint(QPainter::Antialiasing);
  setMinimumHeight(200);
  setSeries({}, {}, false);
}

void SlamMatchChart::setSeries(const QVector<QPointF>& points, const QVector<QPointF>& falseMatches, bool hasTruth) {
  points_->replace(points);
  false_->replace(falseMatches);
  false_->setName(hasTruth ? tr("false match (> 1 m apart): %1").arg(falseMatches.size())
                           : tr("false matches: no ground truth"));
  double tMax = 10, idMax = 10;
  for (const QPointF& p : points) {
    tMax = std::max(tMax, p.x());
    idMax = std::max(idMax, p.y());
  }
  x_->setRange(points.isEmpty() ? 0 : points.front().x(), tMax);
  y_->setRange(0, idMax * 1.05 + 1);
  x_->applyNiceNumbers();
  y_->applyNiceNumbers();
  if (x_->min() < 0 && (points.isEmpty() || points.front().x() >= 0)) x_->setMin(0);
  if (y_->min() < 0) y_->setMin(0);
}

}  // namespace lodestone::app
