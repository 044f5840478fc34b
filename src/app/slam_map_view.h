// SlamMapView: the paper's Figure 19 live, two plots side by side at one common scale: the path
// of odometry alone, and the RatSLAM experience map (links, experiences, the current one, the
// path on the relaxed map), each with the ground truth rigidly aligned onto it when known.
// Auto-fitted, axes labelled in metres.
#pragma once

#include <QLineF>
#include <QPointF>
#include <QRectF>
#include <QVector>
#include <QWidget>

class QPainter;

namespace lodestone::app {

struct SlamMapData {
  QVector<QPointF> odometry;          // dead reckoning alone
  QVector<QPointF> odometryTruth;     // truth aligned onto the odometry path (may be empty)
  QVector<QPointF> experiences;
  QVector<QLineF> links;
  int current = -1;                   // index into experiences
  QVector<QPointF> ratslam;           // the path on the relaxed map
  QVector<QPointF> ratslamTruth;      // truth aligned onto the RatSLAM path (may be empty)
  double ateOdometry = -1, ateRatslam = -1;  // m, negative when unknown
};

class SlamMapView : public QWidget {
  Q_OBJECT

 public:
  explicit SlamMapView(QWidget* parent = nullptr);
  void setData(SlamMapData data);
  const SlamMapData& data() const { return data_; }
  QSize sizeHint() const override { return {760, 380}; }
  QSize minimumSizeHint() const override { return {420, 240}; }

 protected:
  void paintEvent(QPaintEvent* event) override;

 private:
  // Draws one panel into `area` with a world span of `span` metres (both panels share it).
  void drawPanel(QPainter& p, const QRectF& area, const QString& title, const QRectF& world, double span,
                 bool experienceMap) const;

  SlamMapData data_;
};

}  // namespace lodestone::app
