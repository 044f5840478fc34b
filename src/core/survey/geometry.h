// Plane geometry in the site frame (metres, x right, y up): points, polygons and their tests.
#pragma once

#include <vector>

namespace lodestone {

struct Point2 {
  double x = 0.0;
  double y = 0.0;
  friend bool operator==(const Point2&, const Point2&) = default;
};

using Polygon = std::vector<Point2>;

double distance(const Point2& a, const Point2& b);
// Even-odd rule; points exactly on an edge may fall either way.
bool contains(const Polygon& poly, const Point2& p);
double polygon_area(const Polygon& poly);  // absolute area, m^2

struct Bounds {
  double min_x = 0, min_y = 0, max_x = 0, max_y = 0;
  bool valid = false;
  void extend(const Point2& p);
  double width() const { return max_x - min_x; }
  double height() const { return max_y - min_y; }
};

}  // namespace lodestone
