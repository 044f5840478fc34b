// QPainter line chart: frame, ticks, labels, legend, series clipped to the plot area.
#include "line_chart_image.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <QFontMetricsF>
#include <QLocale>
#include <QPainter>
#include <QPainterPath>

namespace lodestone::report {

double nice_step(double span, int max_ticks) {
  if (!(span > 0) || max_ticks < 1) return 1.0;
  const double raw = span / max_ticks;
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * p >= raw) return m * p;
  return 10.0 * p;
}

namespace {
QString tick_text(double v, double step) {
  const int decimals = step >= 1.0 ? 0 : static_cast<int>(std::ceil(-std::log10(step) - 1e-9));
  return QLocale().toString(std::abs(v) < step * 1e-6 ? 0.0 : v, 'f', decimals);
}
}  // namespace

QImage render_line_chart(const LineChart& c, QSize size) {
  QImage img(size, QImage::Format_ARGB32);
  img.fill(Qt::white);
  QPainter p(&img);
  p.setRenderHint(QPainter::Antialiasing);
  const double unit = size.height() / 40.0;  // text height scale
  QFont font = p.font();
  font.setPixelSize(std::max(9, static_cast<int>(unit * 1.3)));
  QFont title_font = font;
  title_font.setBold(true);
  title_font.setPixelSize(std::max(10, static_cast<int>(unit * 1.5)));

  double x0 = std::numeric_limits<double>::infinity(), x1 = -x0, y0 = x0, y1 = -x0;
  for (const auto& s : c.series)
    for (const QPointF& pt : s.points) {
      if (!std::isfinite(pt.x()) || !std::isfinite(pt.y())) continue;
      x0 = std::min(x0, pt.x());
      x1 = std::max(x1, pt.x());
      y0 = std::min(y0, pt.y());
      y1 = std::max(y1, pt.y());
    }
  if (!std::isfinite(x0)) x0 = 0, x1 = 1, y0 = 0, y1 = 1;
  if (!c.fit_x_min) x0 = std::min(x0, c.x_min);
  if (c.y_min) y0 = *c.y_min;
  if (c.y_max) y1 = *c.y_max;
  if (x1 - x0 <= 0) x1 = x0 + 1;
  if (y1 - y0 <= 0) y0 -= 0.5, y1 += 0.5;
  const double xs = nice_step(x1 - x0, 8), ys = nice_step(y1 - y0, 6);
  x0 = std::floor(x0 / xs) * xs;
  x1 = std::ceil(x1 / xs) * xs;
  if (!c.y_min) y0 = std::floor(y0 / ys) * ys;
  if (!c.y_max) y1 = std::ceil(y1 / ys) * ys;

  const QFontMetricsF fm(font);
  // Legend entries side by side, wrapped onto more rows when they do not fit the width.
  std::vector<QPointF> entry_at;
  {
    double lx = fm.height() * 4, row = 0;
    for (const auto& s : c.series) {
      const double w = fm.height() * 3.4 + fm.horizontalAdvance(s.name);
      if (lx + w > size.width() && lx > fm.height() * 4) lx = fm.height() * 4, ++row;
      entry_at.emplace_back(lx, row);
      lx += w;
    }
  }
  const double legend_rows = entry_at.empty() ? 0 : entry_at.back().y() + 1;
  const double legend_h = legend_rows * fm.height() * 1.4 + (entry_at.empty() ? 0 : fm.height() * 0.3);
  const double left = fm.horizontalAdvance(QStringLiteral("-000.0")) + fm.height() * 1.8;
  const QRectF plot(left, fm.height() * 2.2, size.width() - left - fm.height(),
                    size.height() - fm.height() * 2.2 - fm.height() * 3.0 - legend_h);
  auto map = [&](double x, double y) {
    return QPointF(plot.left() + (x - x0) / (x1 - x0) * plot.width(), plot.bottom() - (y - y0) / (y1 - y0) * plot.height());
  };

  p.setFont(title_font);
  p.setPen(Qt::black);
  p.drawText(QRectF(0, 0, size.width(), fm.height() * 2.0), Qt::AlignCenter, c.title);
  p.setFont(font);
  p.setPen(QPen(QColor(225, 225, 225), 1));
  for (double x = x0; x <= x1 + xs * 1e-6; x += xs) p.drawLine(map(x, y0), map(x, y1));
  for (double y = y0; y <= y1 + ys * 1e-6; y += ys) p.drawLine(map(x0, y), map(x1, y));
  p.setPen(Qt::black);
  for (double x = x0; x <= x1 + xs * 1e-6; x += xs) {
    const QPointF a = map(x, y0);
    p.drawText(QRectF(a.x() - 40, a.y() + 2, 80, fm.height()), Qt::AlignHCenter | Qt::AlignTop, tick_text(x, xs));
  }
  for (double y = y0; y <= y1 + ys * 1e-6; y += ys) {
    const QPointF a = map(x0, y);
    p.drawText(QRectF(0, a.y() - fm.height() / 2, a.x() - 4, fm.height()), Qt::AlignRight | Qt::AlignVCenter,
               tick_text(y, ys));
  }
  p.drawText(QRectF(plot.left(), plot.bottom() + fm.height() * 1.1, plot.width(), fm.height() * 1.2), Qt::AlignCenter,
             c.x_label);
  p.save();
  p.translate(fm.height() * 0.2, plot.center().y());
  p.rotate(-90);
  p.drawText(QRectF(-plot.height() / 2, 0, plot.height(), fm.height() * 1.2), Qt::AlignCenter, c.y_label);
  p.restore();
  p.setBrush(Qt::NoBrush);
  p.drawRect(plot);

  p.save();
  p.setClipRect(plot.adjusted(-1, -1, 1, 1));
  for (const auto& s : c.series) {
    QPainterPath path;
    bool started = false;
    QPointF last;
    for (const QPointF& pt : s.points) {
      if (!std::isfinite(pt.x()) || !std::isfinite(pt.y())) continue;
      const QPointF q = map(pt.x(), pt.y());
      if (!started) {
        path.moveTo(s.steps ? map(pt.x(), y0) : q);
        if (s.steps) path.lineTo(q);
        started = true;
      } else {
        if (s.steps) path.lineTo(q.x(), last.y());
        path.lineTo(q);
      }
      last = q;
    }
    if (s.steps && started) path.lineTo(plot.right(), last.y());
    p.setPen(QPen(s.colour, std::max(1.5, unit * 0.18), s.style));
    p.drawPath(path);
  }
  p.restore();

  // Legend under the x label.
  for (size_t k = 0; k < c.series.size(); ++k) {
    const auto& s = c.series[k];
    const double lx = entry_at[k].x();
    const double ly = size.height() - legend_h + entry_at[k].y() * fm.height() * 1.4;
    p.setPen(QPen(s.colour, std::max(1.5, unit * 0.18), s.style));
    p.drawLine(QPointF(lx, ly + fm.height() / 2), QPointF(lx + fm.height() * 2, ly + fm.height() / 2));
    p.setPen(Qt::black);
    p.drawText(QRectF(lx + fm.height() * 2.4, ly, fm.horizontalAdvance(s.name) + 4, fm.height()), Qt::AlignLeft | Qt::AlignVCenter,
               s.name);
  }
  p.end();
  return img;
}

}  // namespace lodestone::report
