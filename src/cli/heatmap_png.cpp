// QImage/QPainter rendering of a heatmap with its legend: CLI output, no window involved.
#include "heatmap_png.h"

#include <QGuiApplication>
#include <QImage>
#include <QPainter>
#include <QPainterPath>
#include <QTransform>
#include <clocale>
#include <cmath>
#include <cstdlib>
#include <memory>

#include "gpmap/gp_fit.h"
#include "gpmap/gp_raster.h"
#include <stdexcept>

#include "field/colormap.h"
#include "survey/unsurveyed_cells.h"

namespace lodestone::cli {

namespace {
// Owned here and destroyed by shutdown_gui_application() before main() returns: as a function
// static it would die after Qt's own thread storage (the font caches), leaking their glyphs.
std::unique_ptr<QGuiApplication>& gui_application() {
  static std::unique_ptr<QGuiApplication> app;
  return app;
}
}  // namespace

void shutdown_gui_application() { gui_application().reset(); }

void ensure_gui_application() {
  if (QGuiApplication::instance()) return;
  if (!std::getenv("QT_QPA_PLATFORM") && !std::getenv("DISPLAY") && !std::getenv("WAYLAND_DISPLAY"))
    setenv("QT_QPA_PLATFORM", "offscreen", 1);
  static int argc = 1;
  static char name[] = "lodestone-cli";
  static char* argv[] = {name, nullptr};
  gui_application() = std::make_unique<QGuiApplication>(argc, argv);
  // QGuiApplication adopts the user's locale for the C library too; the CLI's text and CSV output
  // must keep a decimal point whatever LANG says.
  std::setlocale(LC_NUMERIC, "C");
}

namespace {

Raster field_raster(const SiteData& sd, const HeatmapOptions& o, const RasterParams& rp) {
  switch (o.method) {
    case HeatmapOptions::Method::Idw: return idw_raster(sd.fingerprints, sd.site, o.component, rp);
    case HeatmapOptions::Method::Gp: {
      const GpInput in = gp_input_from_fingerprints(sd.fingerprints, o.component);
      const GpFieldMap map(in, fit_gp(in).hyper);
      return gp_raster(map, sd.fingerprints, sd.site, o.show_sd ? GpRasterValue::Sd : GpRasterValue::Mean, rp);
    }
    case HeatmapOptions::Method::Cells: break;
  }
  return cell_raster(sd.fingerprints, sd.site, o.component, rp);
}

QString method_title(const HeatmapOptions& o) {
  switch (o.method) {
    case HeatmapOptions::Method::Idw: return QStringLiteral("interpolated (IDW)");
    case HeatmapOptions::Method::Gp:
      return o.show_sd ? QStringLiteral("Gaussian process sd") : QStringLiteral("Gaussian process mean");
    case HeatmapOptions::Method::Cells: break;
  }
  return QStringLiteral("cell map");
}


// Frame sizes at a 1000 px wide image; an image u times as wide draws them u times as large.
constexpr double kMargin = 40, kLegendW = 110, kTitleH = 36, kReferenceWidth = 1000;

// u for a map map_w pixels wide: the image is map_w + (2 margin + legend) u = 1000 u wide.
double frame_unit(double map_w) {
  return std::max(1.0, map_w / (kReferenceWidth - 2 * kMargin - kLegendW));
}

}  // namespace

double heatmap_pixels_per_metre(const SiteData& sd, const HeatmapOptions& o, double w_m) {
  if (o.native) {
    if (!sd.site.plan.scaled()) throw std::runtime_error("--native needs a scaled floor plan; site " + sd.site.name + " has none");
    return 1.0 / sd.site.plan.metres_per_pixel;
  }
  // width = map_w + (2 margin + legend) u with u = width / 1000 (at least 1).
  const double u = std::max(1.0, o.width_px / kReferenceWidth);
  const double map_w = o.width_px - (2 * kMargin + kLegendW) * u;
  if (!(map_w >= 100)) throw std::runtime_error("an image " + std::to_string(o.width_px) + " px wide leaves no room for the map");
  return map_w / std::max(w_m, 1e-6);
}

void write_heatmap_image(const SiteData& sd, const HeatmapOptions& o, const std::string& path) {
  ensure_gui_application();
  // The field's extent first (the raster of an empty grid), then a raster no finer than the
  // output: a 200 m floor drawn 1600 px wide needs 0.15 m pixels, not 0.05 m (nine times fewer).
  RasterParams rp;
  rp.metres_per_pixel = 0.05;
  const Raster extent = empty_raster(sd.fingerprints, sd.site, rp);
  const double s = heatmap_pixels_per_metre(sd, o, extent.width * rp.metres_per_pixel);
  rp.metres_per_pixel = std::max(0.05, 1.0 / s);
  const Raster r = field_raster(sd, o, rp);
  const double lo = o.lo.value_or(r.min_value()), hi = o.hi.value_or(r.max_value());
  if (!std::isfinite(lo) || !std::isfinite(hi))
    throw std::runtime_error("no fingerprint of this site has a " + std::string(component_name(o.component)) +
                             " component");
  const std::vector<std::uint8_t> rgba = colorize(r, lo, hi, o.reversed);
  const QImage field(rgba.data(), r.width, r.height, r.width * 4, QImage::Format_RGBA8888);

  const double w_m = r.width * r.metres_per_pixel, h_m = r.height * r.metres_per_pixel;
  const int map_w = static_cast<int>(std::ceil(w_m * s)), map_h = static_cast<int>(std::ceil(h_m * s));
  const double u = frame_unit(map_w);
  const int margin = static_cast<int>(kMargin * u), legend_w = static_cast<int>(kLegendW * u),
            title_h = static_cast<int>(kTitleH * u);
  QImage img(map_w + 2 * margin + legend_w, map_h + 2 * margin + title_h, QImage::Format_ARGB32);
  if (img.isNull())
    throw std::runtime_error("an image of " + std::to_string(map_w) + " x " + std::to_string(map_h) +
                             " px is too large; use a smaller --width");
  img.fill(Qt::white);
  QPainter p(&img);
  p.setRenderHint(QPainter::Antialiasing);
  const QPointF map_origin(margin, margin + title_h);
  auto to_px = [&](const Point2& pt) {
    return QPointF(map_origin.x() + (pt.x - r.origin_x) * s, map_origin.y() + (r.origin_y + h_m - pt.y) * s);
  };
  const FloorPlan& plan = sd.site.plan;
  const bool with_plan = o.draw_plan && plan.scaled() && !plan.image.empty();
  if (with_plan) {
    const QImage plan_image = QImage::fromData(plan.image.data(), static_cast<int>(plan.image.size()));
    if (!plan_image.isNull()) {
      // Plan pixel -> site metres (scale, origin, axis rotation) -> output pixel is affine: read it
      // off three pixels, so a turned plan is drawn turned; clipped to the mapped area.
      const QPointF o = to_px(plan.to_site(0, 0)), du = to_px(plan.to_site(1, 0)) - o, dv = to_px(plan.to_site(0, 1)) - o;
      p.save();
      p.setClipRect(QRectF(map_origin, QSizeF(map_w, map_h)));
      p.setRenderHint(QPainter::SmoothPixmapTransform);
      p.setTransform(QTransform(du.x(), du.y(), dv.x(), dv.y(), o.x(), o.y()));
      p.drawImage(QPointF(0, 0), plan_image);
      p.restore();
    }
  }
  p.setOpacity(with_plan ? 0.75 : 1.0);
  p.drawImage(QRectF(map_origin, QSizeF(map_w, map_h)), field);
  p.setOpacity(1.0);

  // Slashes over grid cells of the rooms that have no fingerprint, and over obstacles (Figure 7).
  p.setPen(QPen(QColor(90, 90, 90), 1.2 * u));
  Bounds area;
  for (const auto& room : sd.site.rooms)
    for (const auto& pt : room.outline) area.extend(pt);
  for (const auto& fp : sd.fingerprints) area.extend(fp.position);
  for (const GridCell& c : unsurveyed_cells(sd, area))
    p.drawLine(to_px(c.corner), to_px({c.corner.x + c.size, c.corner.y + c.size}));
  p.setPen(QPen(Qt::black, 2 * u));
  p.setBrush(Qt::NoBrush);
  QFont label_font = p.font();
  label_font.setPixelSize(static_cast<int>(std::lround(13 * u)));
  p.setFont(label_font);
  for (const auto& room : sd.site.rooms) {
    QPolygonF poly;
    Point2 c{0, 0};
    for (const auto& pt : room.outline) {
      poly << to_px(pt);
      c = {c.x + pt.x / room.outline.size(), c.y + pt.y / room.outline.size()};
    }
    p.setPen(QPen(Qt::black, 2 * u));
    p.drawPolygon(poly);
    const QPointF cp = to_px(c);
    const QRectF box(cp.x() - 80 * u, cp.y() - 10 * u, 160 * u, 20 * u);
    p.setPen(Qt::white);
    p.drawText(box.translated(u, u), Qt::AlignCenter, QString::fromStdString(room.name));
    p.setPen(Qt::black);
    p.drawText(box, Qt::AlignCenter, QString::fromStdString(room.name));
  }
  if (o.show_points) {
    p.setPen(Qt::NoPen);
    p.setBrush(QColor(0, 0, 0, 140));
    for (const auto& fp : sd.fingerprints) p.drawEllipse(to_px(fp.position), 2.0 * u, 2.0 * u);
  }
  // Title and legend.
  QFont title_font = p.font();
  title_font.setPixelSize(static_cast<int>(std::lround(18 * u)));
  title_font.setBold(true);
  p.setFont(title_font);
  p.setPen(Qt::black);
  const QString title = QStringLiteral("%1 - %2 [uT], %3").arg(QString::fromStdString(sd.site.name),
                                                                QString::fromUtf8(component_name(o.component).data(),
                                                                                  static_cast<int>(component_name(o.component).size())),
                                                                method_title(o));
  p.drawText(QRectF(margin, 8 * u, img.width() - 2 * margin, title_h), Qt::AlignLeft | Qt::AlignVCenter, title);
  const QRectF bar(map_origin.x() + map_w + 30 * u, map_origin.y(), 22 * u, map_h);
  QImage ramp(1, 256, QImage::Format_RGB32);
  for (int y = 0; y < 256; ++y) {
    const Rgba c = viridis(1.0 - y / 255.0, o.reversed);
    ramp.setPixel(0, y, qRgb(c.r, c.g, c.b));
  }
  p.drawImage(bar, ramp);
  p.setPen(QPen(Qt::black, u));
  p.setBrush(Qt::NoBrush);
  p.drawRect(bar);
  p.setFont(label_font);
  for (int i = 0; i <= 5; ++i) {
    const double v = lo + (hi - lo) * i / 5.0;
    const double y = bar.bottom() - bar.height() * i / 5.0;
    p.drawLine(QPointF(bar.right(), y), QPointF(bar.right() + 5 * u, y));
    p.drawText(QRectF(bar.right() + 8 * u, y - 9 * u, 70 * u, 18 * u), Qt::AlignLeft | Qt::AlignVCenter,
               QString::number(v, 'f', 1));
  }
  p.drawText(QRectF(bar.left() - 10 * u, bar.bottom() + 6 * u, 90 * u, 18 * u), Qt::AlignLeft, QStringLiteral("uT"));
  // Scale bar: 1 m (or 5 m on large sites).
  // Scale bar: a round length near a fifth of the map's width (1, 2, 5, 10, 20, 50 m ...).
  const double scale_m = scale_bar_length_m(w_m);
  const QPointF sb(map_origin.x(), map_origin.y() + map_h + 18 * u);
  p.setPen(QPen(Qt::black, 3 * u));
  p.drawLine(sb, sb + QPointF(scale_m * s, 0));
  p.setPen(Qt::black);
  p.drawText(QRectF(sb.x() + scale_m * s + 8 * u, sb.y() - 9 * u, 80 * u, 18 * u), Qt::AlignLeft | Qt::AlignVCenter,
             QStringLiteral("%1 m").arg(scale_m));
  p.end();
  if (!img.save(QString::fromStdString(path))) throw std::runtime_error("cannot write image " + path);
}

}  // namespace lodestone::cli
