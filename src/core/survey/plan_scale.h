// Floor-plan calibration maths: the scale from two clicked pixels and a typed distance, the checks
// a surveyor needs before trusting it (a short reference magnifies a click error), the axis
// direction from a click, and re-framing a site when the scale, origin or axis changes so every
// point stays on the same spot of the plan image.
#pragma once

#include "survey/project.h"

namespace lodestone {

struct PlanPixel {
  double u = 0.0;  // image column, pixels (fractional: full-resolution coordinates)
  double v = 0.0;  // image row, pixels, growing downwards
};

struct ScaleReference {
  PlanPixel a, b;
  double distance_m = 0.0;  // the surveyor's measured distance between a and b
};

// Practitioners calibrate from a corridor, not a doorway: under these the reference is "short".
constexpr double kMinReferenceMetres = 5.0;
constexpr double kMinReferencePlanFraction = 0.10;  // of the plan image width

struct ScaleCheck {
  double metres_per_pixel = 0.0;
  double length_px = 0.0;
  double plan_fraction = 0.0;  // length_px / plan width (0 when the width is unknown)
  bool shorter_than_5m = false;
  bool shorter_than_10pct = false;
  // Relative error of the scale caused by one pixel of click error at each end (2 / length_px).
  double click_error_fraction = 0.0;
  bool short_reference() const { return shorter_than_5m || shorter_than_10pct; }
};

// Throws std::invalid_argument when the points coincide (under one pixel apart) or the distance is
// not a positive finite number.
double metres_per_pixel_from(const ScaleReference& ref);
ScaleCheck check_scale_reference(const ScaleReference& ref, int plan_width_px);

// The site position of a plan pixel under `from`, mapped to its position under `to`: the point
// stays on the same plan pixel. Unscaled plans (no pixel mapping yet) leave positions unchanged.
Point2 reframe_point(const FloorPlan& from, const FloorPlan& to, const Point2& p);

// Moves the site to a new plan frame (scale, origin and/or axis rotation): fingerprints, rooms, obstacles, walk
// waypoints and poses keep their plan pixels; so do the grid's lines, with the grid origin the
// equivalent offset in [0, cell) of the one that kept its pixel; the grid cell size (metres) is
// kept. The plan image itself is untouched except for the frame fields.
void reframe_site(SiteData& sd, const FloorPlan& new_frame);

// Convenience: the plan of `plan` with its scale replaced (origin kept).
FloorPlan with_scale(const FloorPlan& plan, double metres_per_pixel);
// ... with the origin moved to a plan pixel (scale kept).
FloorPlan with_origin(const FloorPlan& plan, const PlanPixel& origin);
// ... with the site +x axis at `rotation_deg` (FloorPlan::rotation_deg; normalised to [0, 360)).
FloorPlan with_rotation(const FloorPlan& plan, double rotation_deg);

// The rotation that puts the site +x axis through `along_x`, a plan pixel the surveyor clicked on
// the +x side of the origin: its angle counter-clockwise on screen from the image's rightward
// direction, in [0, 360). Throws std::invalid_argument when the pixel is within one pixel of the
// origin (no direction) or not finite.
double axis_rotation_from(const FloorPlan& plan, const PlanPixel& along_x);

}  // namespace lodestone
