// Painting of the two Figure-19 panels: a shared metric scale so their sizes compare, nice tick
// steps, and a legend strip under both.
#include "slam_map_view.h"

#include <algorithm>
#include <cmath>
#include <functional>

#include <QLocale>
#include <QPainter>
#include <QPainterPath>

namespace lodestone::app {

namespace {

const QColor kOdometry(200, 90, 20);
const QColor kRatslam(30, 90, 200);
const QColor kLink(120, 150, 210);
const QColor kTruth(40, 160, 60);
const QColor kCurrent(220, 30, 30);

QRectF bounds(std::initializer_list<const QVector<QPointF>*> sets) {
  QRectF r;
  bool any = false;
  for (const auto* s : sets)
    for (const QPointF& p : *s) {
      if (!any) r = QRectF(p, QSizeF(0, 0)), any = true;
      r.setLeft(std::min(r.left(), p.x()));
      r.setRight(std::max(r.right(), p.x()));
      r.setTop(std::min(r.top(), p.y()));
      r.setBottom(std::max(r.bottom(), p.y()));
    }
  return any ? r : QRectF(-1, -1, 2, 2);
}

double niceStep(double span, int ticks) {
  const double raw = span / std::max(1, ticks);
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (raw <= m * mag) return m * mag;
  return 10 * mag;
}

void drawPath(QPainter& p, const QVector<QPointF>& pts, const std::function<QPointF(QPointF)>& map, const QPen& pen) {
  if (pts.size() < 2) return;
  QPainterPath path(map(pts.front()));
  for (qsizetype i = 1; i < pts.size(); ++i) path.lineTo(map(pts[i]));
  p.setPen(pen);
  p.setBrush(Qt::NoBrush);
  p.drawPath(path);
}

}  // namespace

SlamMapView::SlamMapView(QWidget* parent) : QWidget(parent) {
  setObjectName(QStringLiteral("slamMapView"));
  setAutoFillBackground(true);
  setBackgroundRole(QPalette::Base);
}

void SlamMapView::setData(SlamMapData data) {
  data_ = std::move(data);
  update();
}

void SlamMapView::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.setRenderHint(QPainter::Antialiasing);
  const QRectF odoWorld = bounds({&data_.odometry, &data_.odometryTruth});
  const QRectF mapWorld = bounds({&data_.experiences, &data_.ratslam, &data_.ratslamTruth});
  const double span = std::max({odoWorld.width(), odoWorld.height(), mapWorld.width(), mapWorld.height(), 2.0}) * 1.08;
  const int legendH = fontMetrics().height() + 10;
  const QRectF all = QRectF(rect()).adjusted(0, 0, 0, -legendH);
  const QRectF left(all.left(), all.top(), all.width() / 2, all.height());
  const QRectF right(all.left() + all.width() / 2, all.top(), all.width() / 2, all.height());
  auto title = [](const QString& name, double ate) {
    return ate >= 0 ? tr("%1 \u2014 ATE %2 m").arg(name).arg(QLocale().toString(ate, 'f', 2)) : name;
  };
  drawPanel(p, left, title(tr("Odometry only"), data_.ateOdometry), odoWorld, span, false);
  drawPanel(p, right, title(tr("RatSLAM experience map"), data_.ateRatslam), mapWorld, span, true);

  // Legend strip.
  const QFontMetrics fm = fontMetrics();
  double x = 12;
  const double y = height() - legendH / 2.0;
  auto item = [&](const QString& text, const QColor& c, int kind) {
    p.setPen(QPen(c, kind == 2 ? 1.0 : 2.0));
    p.setBrush(c);
    if (kind == 1) p.drawEllipse(QPointF(x + 9, y), 3, 3);
    else if (kind == 3) {
      p.setBrush(Qt::NoBrush);
      p.setPen(QPen(c, 2.5));
      p.drawEllipse(QPointF(x + 9, y), 6, 6);
    } else p.drawLine(QPointF(x, y), QPointF(x + 18, y));
    p.setPen(palette().color(QPalette::Text));
    p.drawText(QPointF(x + 24, y + fm.ascent() / 2.0 - 1), text);
    x += 24 + fm.horizontalAdvance(text) + 18;
  };
  item(tr("odometry only"), kOdometry, 0);
  item(tr("RatSLAM path"), kRatslam, 0);
  item(tr("link"), kLink, 2);
  item(tr("experience"), kRatslam, 1);
  item(tr("current experience"), kCurrent, 3);
  if (!data_.odometryTruth.isEmpty() || !data_.ratslamTruth.isEmpty())
    item(tr("ground truth (rigidly aligned)"), kTruth, 0);
}

void SlamMapView::drawPanel(QPainter& p, const QRectF& area, const QString& title, const QRectF& world, double span,
                            bool experienceMap) const {
  const QFontMetrics fm = fontMetrics();
  const double leftM = fm.horizontalAdvance(QStringLiteral("-00.0")) + fm.height() + 10;
  const double bottomM = 2 * fm.height() + 10, topM = fm.height() + 10;
  const QRectF free = area.adjusted(leftM, topM, -10, -bottomM);
  const double side = std::max(10.0, std::min(free.width(), free.height()));
  const QRectF plot(free.left() + (free.width() - side) / 2, free.top() + (free.height() - side) / 2, side, side);
  const double scale = side / span;  // pixels per metre
  const QPointF c = world.center();
  const double x0 = c.x() - span / 2, y0 = c.y() - span / 2;
  auto map = [&](QPointF w) { return QPointF(plot.left() + (w.x() - x0) * scale, plot.bottom() - (w.y() - y0) * scale); };

  const QColor text = palette().color(QPalette::Text);
  p.setPen(text);
  QFont bold = font();
  bold.setBold(true);
  p.setFont(bold);
  p.drawText(QRectF(plot.left(), area.top() + 2, plot.width(), topM - 4), Qt::AlignCenter, title);
  p.setFont(font());

  // Grid, ticks and axis labels.
  const double step = niceStep(span, 8);
  p.setPen(QPen(QColor(225, 225, 225), 1));
  for (double gx = std::ceil(x0 / step) * step; gx <= x0 + span + 1e-9; gx += step) {
    const double px = map({gx, 0}).x();
    p.setPen(QPen(QColor(228, 228, 228), 1));
    p.drawLine(QPointF(px, plot.top()), QPointF(px, plot.bottom()));
    p.setPen(text);
    p.drawText(QRectF(px - 30, plot.bottom() + 2, 60, fm.height()), Qt::AlignHCenter | Qt::AlignTop,
               QLocale().toString(gx, 'f', step < 1 ? 1 : 0));
  }
  for (double gy = std::ceil(y0 / step) * step; gy <= y0 + span + 1e-9; gy += step) {
    const double py = map({0, gy}).y();
    p.setPen(QPen(QColor(228, 228, 228), 1));
    p.drawLine(QPointF(plot.left(), py), QPointF(plot.right(), py));
    p.setPen(text);
    p.drawText(QRectF(plot.left() - leftM + fm.height(), py - fm.height() / 2.0, leftM - fm.height() - 4, fm.height()),
               Qt::AlignRight | Qt::AlignVCenter, QLocale().toString(gy, 'f', step < 1 ? 1 : 0));
  }
  p.setPen(QPen(text, 1));
  p.setBrush(Qt::NoBrush);
  p.drawRect(plot);
  p.drawText(QRectF(plot.left(), plot.bottom() + fm.height() + 4, plot.width(), fm.height()), Qt::AlignCenter,
             tr("x (m)"));
  p.save();
  p.translate(plot.left() - leftM + 2, plot.center().y());
  p.rotate(-90);
  p.drawText(QRectF(-plot.height() / 2, 0, plot.height(), fm.height()), Qt::AlignCenter, tr("y (m)"));
  p.restore();

  p.setClipRect(plot);
  if (!experienceMap) {
    drawPath(p, data_.odometryTruth, map, QPen(kTruth, 1.5));
    drawPath(p, data_.odometry, map, QPen(kOdometry, 1.8));
    if (!data_.odometry.isEmpty()) {
      p.setPen(QPen(kCurrent, 2.5));
      p.drawEllipse(map(data_.odometry.back()), 6, 6);
    }
  } else {
    drawPath(p, data_.ratslamTruth, map, QPen(kTruth, 1.5));
    p.setPen(QPen(kLink, 1.0));
    for (const QLineF& l : data_.links) p.drawLine(map(l.p1()), map(l.p2()));
    drawPath(p, data_.ratslam, map, QPen(kRatslam, 1.2));
    p.setPen(Qt::NoPen);
    p.setBrush(kRatslam);
    for (const QPointF& e : data_.experiences) p.drawEllipse(map(e), 2.2, 2.2);
    if (data_.current >= 0 && data_.current < data_.experiences.size()) {
      p.setBrush(Qt::NoBrush);
      p.setPen(QPen(kCurrent, 2.5));
      p.drawEllipse(map(data_.experiences[data_.current]), 6, 6);
    }
  }
  p.setClipping(false);
}

}  // namespace lodestone::app
