// CalibrationProjectionView: square uT axes with ticks, the samples as dots, circles as outlines.
#include "calibration_projection_view.h"

#include <algorithm>
#include <cmath>

#include <QLocale>
#include <QPainter>
#include <QPainterPath>

namespace lodestone::app {

namespace {

const QColor kRaw(70, 110, 190);
const QColor kCorrected(230, 120, 20);

QString axisName(int axis) { return QStringList{QStringLiteral("x'"), QStringLiteral("y'"), QStringLiteral("z'")}[axis]; }

double niceStep(double span) {
  const double raw = span / 8.0;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * mag >= raw) return m * mag;
  return 10.0 * mag;
}

}  // namespace

CalibrationProjectionView::CalibrationProjectionView(QWidget* parent) : QWidget(parent) {
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
}

void CalibrationProjectionView::setPlot(models::ProjectionPlot plot, bool showCorrected) {
  plot_ = std::move(plot);
  corrected_ = showCorrected;
  update();
}

void CalibrationProjectionView::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.setRenderHint(QPainter::Antialiasing);
  p.fillRect(rect(), palette().base());
  const QFontMetrics fm = p.fontMetrics();
  const QString title = tr("%1 \u2013 %2 plane").arg(axisName(plot_.axes[0]), axisName(plot_.axes[1]));
  const int margin = fm.height() * 2 + 4, left = fm.horizontalAdvance(QStringLiteral("-888")) + fm.height() + 8;
  const QRect area(left, fm.height() + 8, std::max(10, width() - left - 10), std::max(10, height() - margin - fm.height() - 10));
  const int side = std::min(area.width(), area.height());
  const QRect box(area.left() + (area.width() - side) / 2, area.top() + (area.height() - side) / 2, side, side);

  // Bounds: everything drawn (both data sets and circles) on one square scale, 0 included.
  double lo_x = 0, hi_x = 0, lo_y = 0, hi_y = 0;
  const auto grow = [&](const QPointF& q, double r = 0.0) {
    lo_x = std::min(lo_x, q.x() - r), hi_x = std::max(hi_x, q.x() + r);
    lo_y = std::min(lo_y, q.y() - r), hi_y = std::max(hi_y, q.y() + r);
  };
  for (const QPointF& q : plot_.raw) grow(q);
  if (plot_.before) grow(plot_.before->centre, plot_.before->radius);
  if (corrected_) {
    for (const QPointF& q : plot_.corrected) grow(q);
    if (plot_.after) grow(plot_.after->centre, plot_.after->radius);
  }
  if (hi_x - lo_x < 20) hi_x = lo_x + 20;  // an empty plot still shows a readable scale
  double span = std::max(hi_x - lo_x, hi_y - lo_y) * 1.08;
  const double cx = 0.5 * (lo_x + hi_x), cy = 0.5 * (lo_y + hi_y);
  const double x0 = cx - span / 2, y0 = cy - span / 2;
  const double scale = side / span;
  const auto map = [&](const QPointF& q) {
    return QPointF(box.left() + (q.x() - x0) * scale, box.bottom() - (q.y() - y0) * scale);
  };

  // Grid and ticks.
  const double step = niceStep(span);
  p.setPen(QPen(palette().mid().color(), 0.5));
  p.setFont(font());
  for (double v = std::ceil(x0 / step) * step; v <= x0 + span; v += step) {
    const double x = map({v, 0}).x();
    p.setPen(QPen(palette().midlight().color(), std::abs(v) < 1e-9 ? 1.2 : 0.5));
    p.drawLine(QPointF(x, box.top()), QPointF(x, box.bottom()));
    p.setPen(palette().text().color());
    const QString s = QLocale().toString(v, 'g', 4);
    p.drawText(QPointF(x - fm.horizontalAdvance(s) / 2.0, box.bottom() + fm.ascent() + 2), s);
  }
  for (double v = std::ceil(y0 / step) * step; v <= y0 + span; v += step) {
    const double y = map({0, v}).y();
    p.setPen(QPen(palette().midlight().color(), std::abs(v) < 1e-9 ? 1.2 : 0.5));
    p.drawLine(QPointF(box.left(), y), QPointF(box.right(), y));
    p.setPen(palette().text().color());
    const QString s = QLocale().toString(v, 'g', 4);
    p.drawText(QPointF(box.left() - fm.horizontalAdvance(s) - 4, y + fm.ascent() / 2.0 - 1), s);
  }
  p.setPen(palette().mid().color());
  p.drawRect(box);
  p.setPen(palette().text().color());
  p.drawText(QRect(0, 2, width(), fm.height() + 4), Qt::AlignHCenter, title);
  p.drawText(QRect(box.left(), box.bottom() + fm.height() + 2, box.width(), fm.height() + 2), Qt::AlignHCenter,
             tr("%1 (\u00b5T)").arg(axisName(plot_.axes[0])));
  p.save();
  p.translate(fm.height() / 2.0 + 2, box.center().y());
  p.rotate(-90);
  p.drawText(QRect(-box.height() / 2, -fm.height() / 2, box.height(), fm.height() + 2), Qt::AlignCenter,
             tr("%1 (\u00b5T)").arg(axisName(plot_.axes[1])));
  p.restore();

  p.setClipRect(box);
  const auto dots = [&](const std::vector<QPointF>& pts, QColor c) {
    c.setAlpha(pts.size() > 1500 ? 90 : 150);
    p.setPen(Qt::NoPen);
    p.setBrush(c);
    for (const QPointF& q : pts) p.drawEllipse(map(q), 1.8, 1.8);
  };
  const auto circle = [&](const models::PlotCircle& c, const QColor& colour) {
    p.setPen(QPen(colour.darker(130), 2.0));
    p.setBrush(Qt::NoBrush);
    p.drawEllipse(map(c.centre), c.radius * scale, c.radius * scale);
    p.drawLine(map(c.centre) - QPointF(5, 0), map(c.centre) + QPointF(5, 0));
    p.drawLine(map(c.centre) - QPointF(0, 5), map(c.centre) + QPointF(0, 5));
  };
  dots(plot_.raw, kRaw);
  if (corrected_) dots(plot_.corrected, kCorrected);
  if (plot_.before) circle(*plot_.before, kRaw);
  if (corrected_ && plot_.after) circle(*plot_.after, kCorrected);
  p.setClipping(false);

  // Legend.
  int ly = box.top() + 4;
  const bool two = corrected_ && !plot_.corrected.empty();
  if (!plot_.raw.empty()) {
    QColor bg = palette().base().color();
    bg.setAlpha(220);
    const int w = fm.horizontalAdvance(tr("after calibration")) + 26;
    p.fillRect(QRect(box.left() + 2, ly - 2, w, (fm.height() + 2) * (two ? 2 : 1) + 4), bg);
  }
  const auto legend = [&](const QString& text, const QColor& c) {
    p.setPen(Qt::NoPen);
    p.setBrush(c);
    p.drawEllipse(QPointF(box.left() + 10, ly + fm.height() / 2.0), 4, 4);
    p.setPen(palette().text().color());
    p.drawText(QPointF(box.left() + 18, ly + fm.ascent()), text);
    ly += fm.height() + 2;
  };
  if (!plot_.raw.empty()) legend(corrected_ ? tr("before (raw)") : tr("raw samples"), kRaw);
  if (two) legend(tr("after calibration"), kCorrected);
}

}  // namespace lodestone::app
