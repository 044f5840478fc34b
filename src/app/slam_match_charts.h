// SlamMatchChart: one of the paper's two Figure-18 matching diagrams (template id against time, or
// experience id against time): every step a dot, the false matches (the matched place was first
// seen more than 1 m away, by ground truth) as red crosses on top. Series refilled with replace().
#pragma once

#include <QPointF>
#include <QString>
#include <QVector>
#include <QtCharts/QChartView>

QT_BEGIN_NAMESPACE
class QScatterSeries;
class QValueAxis;
QT_END_NAMESPACE

namespace lodestone::app {

class SlamMatchChart : public QChartView {
  Q_OBJECT

 public:
  SlamMatchChart(const QString& title, const QString& idLabel, QWidget* parent = nullptr);

  // points: (t s, id); falseMatches: the subset to mark. hasTruth: say when there is no truth to
  // mark false matches against.
  void setSeries(const QVector<QPointF>& points, const QVector<QPointF>& falseMatches, bool hasTruth);
  const QScatterSeries* points() const { return points_; }
  const QScatterSeries* falseMatches() const { return false_; }

 private:
  QScatterSeries* points_;
  QScatterSeries* false_;
  QValueAxis* x_;
  QValueAxis* y_;
  QString title_;
};

}  // namespace lodestone::app
