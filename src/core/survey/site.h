// A surveyed site: its floor plan reference, rooms (named polygons) and obstacles, in site metres.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "survey/geometry.h"

namespace lodestone {

// How floor-plan pixels map to site metres. With (du, dv) = (u - origin_u_px, origin_v_px - v)
// (image rows grow downwards, so +dv is up on screen) and r = rotation_deg:
//   x = (du cos r + dv sin r) * m_per_px,   y = (dv cos r - du sin r) * m_per_px.
// rotation_deg is the angle of the site +x axis counter-clockwise on screen from the image's
// rightward direction; site +y is always 90 degrees counter-clockwise from +x. So rotation 0 is
// x right, y up; rotation 90 is x up, y left (a pixel right of the origin is at site -y).
struct FloorPlan {
  std::string image_path;             // file the plan was imported from (may be empty)
  std::vector<std::uint8_t> image;    // embedded encoded image (PNG/JPEG bytes), may be empty
  int width_px = 0;
  int height_px = 0;
  double metres_per_pixel = 0.0;      // 0 = not scaled yet
  double origin_u_px = 0.0;           // pixel of the site origin
  double origin_v_px = 0.0;
  double rotation_deg = 0.0;          // site +x axis, counter-clockwise on screen from image right

  bool scaled() const { return metres_per_pixel > 0.0; }
  // Exact inverses of each other (to rounding); rotation 0 gives bit-identical results to the
  // unrotated formulas above.
  Point2 to_site(double u_px, double v_px) const;
  void to_pixel(const Point2& p, double& u_px, double& v_px) const;
};

// Optional link from the site frame to WGS84 for GeoJSON export: the site origin at (lat, lon),
// the site's +y axis rotated clockwise from north by rotation_deg.
struct GeoReference {
  double origin_lat_deg = 0.0;
  double origin_lon_deg = 0.0;
  double rotation_deg = 0.0;
};

struct Room {
  std::string name;
  Polygon outline;
};

struct Site {
  std::string name;
  FloorPlan plan;
  std::vector<Room> rooms;
  std::vector<Polygon> obstacles;     // cabinets, wardrobes: cells inside are not surveyed
  std::optional<GeoReference> geo;
  double grid_cell_m = 1.0;           // survey grid spacing (paper: 1 m, bedroom 0.5 m)
  Point2 grid_origin{0.0, 0.0};

  // Index of the first room containing p, or -1.
  int room_at(const Point2& p) const;
  int room_index(const std::string& name) const;  // -1 when absent
  bool in_obstacle(const Point2& p) const;
};

}  // namespace lodestone
