// What the calibration page draws, computed here so the widgets only paint: the three 2-D
// projections (XY, XZ, YZ) of the raw and corrected samples with their fitted circles, as the
// paper's Figures 2-3, and the coverage cells (sphere regions or circle sectors) with their counts.
#pragma once

#include <optional>
#include <span>
#include <vector>

#include <QPointF>

#include "calibration/calibrator.h"

namespace lodestone::models {

struct PlotCircle {
  QPointF centre;   // uT, in the projection's axes
  double radius = 0.0;
};

// One projection: sensor axis `axes[0]` across, `axes[1]` up, in uT.
struct ProjectionPlot {
  lodestone::RotationPlane plane = lodestone::RotationPlane::XY;
  std::array<int, 2> axes = {0, 1};
  std::vector<QPointF> raw;
  std::vector<QPointF> corrected;     // with the fit applied (empty without a fit)
  std::optional<PlotCircle> before;   // the fitted circle in raw coordinates
  std::optional<PlotCircle> after;    // the same circle once corrected (centred on 0)
};

// For a sphere or ellipsoid fit each projection's circle is the outline of the fitted sphere (all
// rotations about the projection's normal lie inside it); for a circle fit only its own plane has one.
ProjectionPlot make_projection(std::span<const lodestone::Vec3> raw, const lodestone::CalibrationResult* fit,
                               lodestone::RotationPlane plane);

// One coverage cell on an equal-area map: sphere regions are rectangles in (longitude, z) (the
// cylindrical equal-area projection maps Leopardi's zones to rows of equal rectangles); a
// circle's sectors span the full height.
struct CoverageCell {
  double phi0 = 0.0, phi1 = 0.0;   // longitude (or sector angle), radians, 0..2 pi
  double z0 = -1.0, z1 = 1.0;      // bottom and top, -1..1
  int count = 0;
};
struct CoverageMap {
  lodestone::CoverageKind kind = lodestone::CoverageKind::Sphere;
  std::vector<CoverageCell> cells;
  int empty() const;
};

// The cells of `fit` (its quality.region_counts); without a fit, the 100 empty sphere regions.
CoverageMap make_coverage(const lodestone::CalibrationResult* fit, int regions = 100);

}  // namespace lodestone::models
