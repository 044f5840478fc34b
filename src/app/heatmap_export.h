// The heatmap as a picture to hand on: what the Floor plan page's view shows (plan, map, rooms,
// slashes, scale bar) beside its colour legend, under a title naming the site, component and map.
#pragma once

#include <QImage>
#include <QString>

namespace lodestone::app {

class ColorLegend;
class FloorPlanView;

QImage renderHeatmapExport(FloorPlanView* view, ColorLegend* legend, const QString& title);
// False with *error set when the file cannot be written.
bool saveHeatmapExport(const QImage& image, const QString& path, QString* error);

}  // namespace lodestone::app
