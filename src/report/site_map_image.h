// The site as an image for the report: the cell map of a field component in viridis (the paper's
// Figure 7), room outlines and names, slashes over unsurveyed cells, a legend in uT and a scale
// bar; optionally a route drawn over it, true in blue and estimated in green (Figure 16).
#pragma once

#include <vector>

#include <QImage>
#include <QString>

#include "field/field_components.h"
#include "survey/project.h"

namespace lodestone::report {

struct RouteOverlay {
  std::vector<Point2> truth, estimates;  // per route point
};

struct SiteMapOptions {
  Component component = Component::F;
  double pixels_per_metre = 30.0;
  // A large floor is drawn at a smaller scale so the map is at most this wide: the report shows it
  // at page width, and its text, legend and scale bar keep a readable size only if the image does
  // not dwarf them (a 236 m floor at 30 px/m would be 7,000 px wide with 12 px text).
  int max_map_width_px = 900;
  QString title;                         // drawn above the map
  const RouteOverlay* route = nullptr;   // borrowed; nullptr: heatmap only
};

// Throws std::runtime_error when no fingerprint of the site has the component.
QImage render_site_map(const SiteData& site, const SiteMapOptions& options);

// Two maps side by side (Figure 16: room unknown left, room known right).
QImage side_by_side(const QImage& left, const QImage& right);

}  // namespace lodestone::report
