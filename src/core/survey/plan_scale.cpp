// Two-point scale, reference checks, axis direction and site re-framing in plain geometry (no Qt).
#include "survey/plan_scale.h"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace lodestone {

namespace {
double pixel_length(const ScaleReference& ref) { return std::hypot(ref.b.u - ref.a.u, ref.b.v - ref.a.v); }
}  // namespace

double metres_per_pixel_from(const ScaleReference& ref) {
  if (!std::isfinite(ref.distance_m) || !(ref.distance_m > 0.0))
    throw std::invalid_argument("the reference distance must be a positive number of metres");
  const double px = pixel_length(ref);
  if (!std::isfinite(px) || px < 1.0)
    throw std::invalid_argument("the two reference points must be at least one pixel apart");
  return ref.distance_m / px;
}

ScaleCheck check_scale_reference(const ScaleReference& ref, int plan_width_px) {
  ScaleCheck c;
  c.metres_per_pixel = metres_per_pixel_from(ref);
  c.length_px = pixel_length(ref);
  c.plan_fraction = plan_width_px > 0 ? c.length_px / plan_width_px : 0.0;
  c.shorter_than_5m = ref.distance_m < kMinReferenceMetres;
  c.shorter_than_10pct = plan_width_px > 0 && c.plan_fraction < kMinReferencePlanFraction;
  c.click_error_fraction = 2.0 / c.length_px;
  return c;
}

Point2 reframe_point(const FloorPlan& from, const FloorPlan& to, const Point2& p) {
  if (!from.scaled() || !to.scaled()) return p;
  double u = 0, v = 0;
  from.to_pixel(p, u, v);
  return to.to_site(u, v);
}

void reframe_site(SiteData& sd, const FloorPlan& new_frame) {
  FloorPlan& plan = sd.site.plan;
  const FloorPlan old = plan;
  auto move = [&](Point2& p) { p = reframe_point(old, new_frame, p); };
  for (auto& fp : sd.fingerprints) move(fp.position);
  for (auto& room : sd.site.rooms)
    for (auto& p : room.outline) move(p);
  for (auto& obstacle : sd.site.obstacles)
    for (auto& p : obstacle) move(p);
  for (auto& walk : sd.walks) {
    for (auto& w : walk.waypoints) move(w.position);
    for (auto& p : walk.poses) move(p);
  }
  move(sd.site.grid_origin);
  // The grid is periodic: any of its lines can be the origin. Moving the site origin far (a corner
  // of a large plan) would otherwise leave an offset of -100 m for what is a 0.3 m shift of the
  // lines; keep the equivalent offset in [0, cell) along each axis.
  if (const double cell = sd.site.grid_cell_m; std::isfinite(cell) && cell > 0.0) {
    for (double* c : {&sd.site.grid_origin.x, &sd.site.grid_origin.y}) {
      *c = std::fmod(*c, cell);
      if (*c < 0.0) *c += cell;
      if (*c >= cell) *c = 0.0;  // -1e-17 + cell rounds to cell
    }
  }
  plan.metres_per_pixel = new_frame.metres_per_pixel;
  plan.origin_u_px = new_frame.origin_u_px;
  plan.origin_v_px = new_frame.origin_v_px;
  plan.rotation_deg = new_frame.rotation_deg;
}

FloorPlan with_scale(const FloorPlan& plan, double metres_per_pixel) {
  if (!std::isfinite(metres_per_pixel) || !(metres_per_pixel > 0.0))
    throw std::invalid_argument("metres per pixel must be positive");
  FloorPlan out = plan;
  out.metres_per_pixel = metres_per_pixel;
  return out;
}

FloorPlan with_origin(const FloorPlan& plan, const PlanPixel& origin) {
  FloorPlan out = plan;
  out.origin_u_px = origin.u;
  out.origin_v_px = origin.v;
  return out;
}

FloorPlan with_rotation(const FloorPlan& plan, double rotation_deg) {
  if (!std::isfinite(rotation_deg)) throw std::invalid_argument("the axis rotation must be a finite angle");
  FloorPlan out = plan;
  double r = std::fmod(rotation_deg, 360.0);
  if (r < 0) r += 360.0;
  out.rotation_deg = r == 360.0 ? 0.0 : r;  // fmod of a tiny negative angle can round up to 360
  return out;
}

double axis_rotation_from(const FloorPlan& plan, const PlanPixel& along_x) {
  const double du = along_x.u - plan.origin_u_px, dv = plan.origin_v_px - along_x.v;  // dv: up on screen
  if (!std::isfinite(du) || !std::isfinite(dv) || std::hypot(du, dv) < 1.0)
    throw std::invalid_argument("the axis point must be at least one pixel away from the origin");
  return with_rotation(plan, std::atan2(dv, du) * (180.0 / std::numbers::pi)).rotation_deg;
}

}  // namespace lodestone
