// Floor-plan pixel/metre conversion (scale, origin, axis rotation) and room look-up.
#include "survey/site.h"

#include <cmath>
#include <numbers>

namespace lodestone {

namespace {

// cos and sin of the rotation, exact at multiples of 90 degrees (the common case of a plan drawn
// sideways), so a quarter turn maps whole pixels to exact metres and back.
void rotation_cos_sin(double deg, double& c, double& s) {
  double r = std::fmod(deg, 360.0);
  if (r < 0) r += 360.0;
  if (r == 0.0) { c = 1; s = 0; return; }
  if (r == 90.0) { c = 0; s = 1; return; }
  if (r == 180.0) { c = -1; s = 0; return; }
  if (r == 270.0) { c = 0; s = -1; return; }
  const double rad = r * (std::numbers::pi / 180.0);
  c = std::cos(rad);
  s = std::sin(rad);
}

}  // namespace

Point2 FloorPlan::to_site(double u_px, double v_px) const {
  const double du = u_px - origin_u_px, dv = origin_v_px - v_px;
  if (rotation_deg == 0.0) return {du * metres_per_pixel, dv * metres_per_pixel};
  double c = 1, s = 0;
  rotation_cos_sin(rotation_deg, c, s);
  return {(du * c + dv * s) * metres_per_pixel, (dv * c - du * s) * metres_per_pixel};
}

void FloorPlan::to_pixel(const Point2& p, double& u_px, double& v_px) const {
  const double x = p.x / metres_per_pixel, y = p.y / metres_per_pixel;
  if (rotation_deg == 0.0) {
    u_px = origin_u_px + x;
    v_px = origin_v_px - y;
    return;
  }
  double c = 1, s = 0;
  rotation_cos_sin(rotation_deg, c, s);
  u_px = origin_u_px + (x * c - y * s);
  v_px = origin_v_px - (x * s + y * c);
}

int Site::room_at(const Point2& p) const {
  for (size_t i = 0; i < rooms.size(); ++i)
    if (contains(rooms[i].outline, p)) return static_cast<int>(i);
  return -1;
}

int Site::room_index(const std::string& room_name) const {
  for (size_t i = 0; i < rooms.size(); ++i)
    if (rooms[i].name == room_name) return static_cast<int>(i);
  return -1;
}

bool Site::in_obstacle(const Point2& p) const {
  for (const auto& o : obstacles)
    if (contains(o, p)) return true;
  return false;
}

}  // namespace lodestone
