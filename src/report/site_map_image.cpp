// QPainter rendering of the site map with an optional route overlay.
#include "site_map_image.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <QLocale>
#include <QPainter>
#include <QPainterPath>

#include "field/colormap.h"
#include "field/field_raster.h"
#include "survey/unsurveyed_cells.h"

namespace lodestone::report {

QImage render_site_map(const SiteData& sd, const SiteMapOptions& o) {
  RasterParams rp;
  rp.metres_per_pixel = 0.05;
  // The scale from the field's extent, then a raster no finer than the output pixels.
  const Raster extent = empty_raster(sd.fingerprints, sd.site, rp);
  const double extent_m = std::max(extent.width * rp.metres_per_pixel, 1e-3);
  const double s = std::min(o.pixels_per_metre, o.max_map_width_px / extent_m);
  rp.metres_per_pixel = std::max(0.05, 1.0 / s);
  const Raster r = cell_raster(sd.fingerprints, sd.site, o.component, rp);
  const double lo = r.min_value(), hi = r.max_value();
  if (!std::isfinite(lo) || !std::isfinite(hi))
    throw std::runtime_error("no fingerprint of site " + sd.site.name + " has a " +
                             std::string(component_name(o.component)) + " component");
  const std::vector<std::uint8_t> rgba = colorize(r, lo, hi);
  const QImage field(rgba.data(), r.width, r.height, r.width * 4, QImage::Format_RGBA8888);

  const double w_m = r.width * r.metres_per_pixel, h_m = r.height * r.metres_per_pixel;
  const int margin = 24, legend_w = 90, title_h = o.title.isEmpty() ? 0 : 30;
  const int map_w = static_cast<int>(std::ceil(w_m * s)), map_h = static_cast<int>(std::ceil(h_m * s));
  QImage img(map_w + 2 * margin + legend_w, map_h + 2 * margin + title_h + 10, QImage::Format_ARGB32);
  img.fill(Qt::white);
  QPainter p(&img);
  p.setRenderHint(QPainter::Antialiasing);
  const QPointF origin(margin, margin + title_h);
  auto px = [&](const Point2& pt) {
    return QPointF(origin.x() + (pt.x - r.origin_x) * s, origin.y() + (r.origin_y + h_m - pt.y) * s);
  };
  p.drawImage(QRectF(origin, QSizeF(map_w, map_h)), field);
  p.setPen(QPen(QColor(90, 90, 90), 1.0));
  Bounds area;
  for (const auto& room : sd.site.rooms)
    for (const auto& pt : room.outline) area.extend(pt);
  for (const auto& fp : sd.fingerprints) area.extend(fp.position);
  for (const GridCell& c : unsurveyed_cells(sd, area)) p.drawLine(px(c.corner), px({c.corner.x + c.size, c.corner.y + c.size}));

  QFont font = p.font();
  font.setPixelSize(12);
  p.setFont(font);
  for (const auto& room : sd.site.rooms) {
    QPolygonF poly;
    Point2 c{0, 0};
    for (const auto& pt : room.outline) {
      poly << px(pt);
      c = {c.x + pt.x / static_cast<double>(room.outline.size()), c.y + pt.y / static_cast<double>(room.outline.size())};
    }
    p.setPen(QPen(Qt::black, 1.5));
    p.setBrush(Qt::NoBrush);
    p.drawPolygon(poly);
    const QPointF cp = px(c);
    p.setPen(Qt::white);
    p.drawText(QRectF(cp.x() - 59, cp.y() - 9, 120, 20), Qt::AlignCenter, QString::fromStdString(room.name));
    p.setPen(Qt::black);
    p.drawText(QRectF(cp.x() - 60, cp.y() - 10, 120, 20), Qt::AlignCenter, QString::fromStdString(room.name));
  }
  if (o.route) {
    auto line = [&](const std::vector<Point2>& pts, const QColor& colour, double width) {
      if (pts.empty()) return;
      QPainterPath path(px(pts.front()));
      for (size_t i = 1; i < pts.size(); ++i) path.lineTo(px(pts[i]));
      p.setPen(QPen(colour, width, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
      p.setBrush(Qt::NoBrush);
      p.drawPath(path);
    };
    line(o.route->truth, QColor(255, 255, 255, 200), 5.0);  // a halo keeps the lines legible on any colour
    line(o.route->truth, QColor(20, 60, 220), 2.5);
    line(o.route->estimates, QColor(255, 255, 255, 200), 4.0);
    line(o.route->estimates, QColor(0, 160, 40), 2.0);
  }
  if (!o.title.isEmpty()) {
    QFont tf = font;
    tf.setPixelSize(15);
    tf.setBold(true);
    p.setFont(tf);
    p.setPen(Qt::black);
    p.drawText(QRectF(margin, 4, img.width() - 2 * margin, title_h), Qt::AlignLeft | Qt::AlignVCenter, o.title);
    p.setFont(font);
  }
  // Legend bar in uT.
  const QRectF bar(origin.x() + map_w + 20, origin.y(), 18, map_h);
  QImage ramp(1, 256, QImage::Format_RGB32);
  for (int y = 0; y < 256; ++y) {
    const Rgba c = viridis(1.0 - y / 255.0);
    ramp.setPixel(0, y, qRgb(c.r, c.g, c.b));
  }
  p.drawImage(bar, ramp);
  p.setPen(Qt::black);
  p.setBrush(Qt::NoBrush);
  p.drawRect(bar);
  for (int i = 0; i <= 4; ++i) {
    const double v = lo + (hi - lo) * i / 4.0;
    const double y = bar.bottom() - bar.height() * i / 4.0;
    p.drawLine(QPointF(bar.right(), y), QPointF(bar.right() + 4, y));
    p.drawText(QRectF(bar.right() + 6, y - 8, 60, 16), Qt::AlignLeft | Qt::AlignVCenter, QLocale().toString(v, 'f', 1));
  }
  p.drawText(QRectF(bar.left() - 6, bar.bottom() + 4, 80, 16), Qt::AlignLeft,
             QStringLiteral("%1 [\u00b5T]").arg(QString::fromUtf8(component_name(o.component).data(),
                                                                   static_cast<int>(component_name(o.component).size()))));
  const double scale_m = scale_bar_length_m(w_m);
  const QPointF sb(origin.x(), origin.y() + map_h + 14);
  p.setPen(QPen(Qt::black, 3));
  p.drawLine(sb, sb + QPointF(scale_m * s, 0));
  p.setPen(Qt::black);
  p.drawText(QRectF(sb.x() + scale_m * s + 6, sb.y() - 8, 60, 16), Qt::AlignLeft | Qt::AlignVCenter,
             QStringLiteral("%1 m").arg(scale_m));
  p.end();
  return img;
}

QImage side_by_side(const QImage& left, const QImage& right) {
  QImage img(left.width() + right.width(), std::max(left.height(), right.height()), QImage::Format_ARGB32);
  img.fill(Qt::white);
  QPainter p(&img);
  p.drawImage(0, 0, left);
  p.drawImage(left.width(), 0, right);
  p.end();
  return img;
}

}  // namespace lodestone::report
