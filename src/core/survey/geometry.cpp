// Point-in-polygon, areas and bounding boxes for rooms, obstacles and fingerprints.
#include "survey/geometry.h"

#include <algorithm>
#include <cmath>

namespace lodestone {

double distance(const Point2& a, const Point2& b) { return std::hypot(a.x - b.x, a.y - b.y); }

bool contains(const Polygon& poly, const Point2& p) {
  bool inside = false;
  const size_t n = poly.size();
  for (size_t i = 0, j = n - 1; i < n; j = i++) {
    const Point2& a = poly[i];
    const Point2& b = poly[j];
    if ((a.y > p.y) != (b.y > p.y)) {
      const double x_cross = a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y);
      if (p.x < x_cross) inside = !inside;
    }
  }
  return inside;
}

double polygon_area(const Polygon& poly) {
  double twice = 0.0;
  const size_t n = poly.size();
  for (size_t i = 0, j = n - 1; i < n; j = i++) twice += poly[j].x * poly[i].y - poly[i].x * poly[j].y;
  return std::abs(twice) / 2.0;
}

void Bounds::extend(const Point2& p) {
  if (!valid) {
    min_x = max_x = p.x;
    min_y = max_y = p.y;
    valid = true;
    return;
  }
  min_x = std::min(min_x, p.x);
  max_x = std::max(max_x, p.x);
  min_y = std::min(min_y, p.y);
  max_y = std::max(max_y, p.y);
}

}  // namespace lodestone
