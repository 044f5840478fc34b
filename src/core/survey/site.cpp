// Floor-plan pixel/metre conversion and room look-up.
#include "survey/site.h"

namespace lodestone {

Point2 FloorPlan::to_site(double u_px, double v_px) const {
  return {(u_px - origin_u_px) * metres_per_pixel, (origin_v_px - v_px) * metres_per_pixel};
}

void FloorPlan::to_pixel(const Point2& p, double& u_px, double& v_px) const {
  u_px = origin_u_px + p.x / metres_per_pixel;
  v_px = origin_v_px - p.y / metres_per_pixel;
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
