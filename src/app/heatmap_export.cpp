// Composes the view's viewport (which draws the scale bar itself) and the legend into one image.
#include "heatmap_export.h"

#include <algorithm>

#include <QCoreApplication>
#include <QFileInfo>
#include <QPainter>

#include "color_legend.h"
#include "floor_plan_view.h"

namespace lodestone::app {

QImage renderHeatmapExport(FloorPlanView* view, ColorLegend* legend, const QString& title) {
  const QImage map = view->viewport()->grab().toImage();
  const QImage key = legend->grab().toImage();
  QFont font = view->font();
  font.setPointSizeF(font.pointSizeF() * 1.25);
  font.setBold(true);
  const QFontMetrics fm(font);
  const int margin = 12, titleH = fm.height() + 2 * margin;
  const int w = margin + map.width() + margin + key.width() + margin;
  const int h = titleH + std::max(map.height(), key.height()) + margin;
  QImage out(w, h, QImage::Format_ARGB32);
  out.fill(Qt::white);
  QPainter p(&out);
  p.setFont(font);
  p.setPen(Qt::black);
  p.drawText(QRect(margin, 0, w - 2 * margin, titleH), Qt::AlignLeft | Qt::AlignVCenter, title);
  p.drawImage(QPoint(margin, titleH), map);
  p.setPen(QColor(180, 180, 180));
  p.drawRect(QRect(QPoint(margin, titleH), map.size()).adjusted(0, 0, -1, -1));
  p.drawImage(QPoint(margin + map.width() + margin, titleH), key);
  p.end();
  return out;
}

bool saveHeatmapExport(const QImage& image, const QString& path, QString* error) {
  if (image.save(path, "PNG")) return true;
  if (error)
    *error = QCoreApplication::translate("HeatmapExport", "%1 could not be written (check the folder exists and is writable).")
                 .arg(QFileInfo(path).absoluteFilePath());
  return false;
}

}  // namespace lodestone::app
