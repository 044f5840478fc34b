// Projection and coverage data for the calibration page.
#include "calibration_plots.h"

#include <algorithm>
#include <numbers>

#include "calibration/apply_calibration.h"
#include "calibration/sphere_regions.h"

namespace lodestone::models {

namespace {
QPointF project(const lodestone::Vec3& v, const std::array<int, 2>& axes) { return {v[axes[0]], v[axes[1]]}; }
}  // namespace

ProjectionPlot make_projection(std::span<const lodestone::Vec3> raw, const lodestone::CalibrationResult* fit,
                               lodestone::RotationPlane plane) {
  ProjectionPlot p;
  p.plane = plane;
  p.axes = lodestone::in_plane_axes(plane);
  p.raw.reserve(raw.size());
  for (const lodestone::Vec3& v : raw) p.raw.push_back(project(v, p.axes));
  if (!fit) return p;
  const lodestone::Calibration& c = fit->calibration;
  // The "after" view removes everything the model fitted, so a good fit shows a circle on 0.
  p.corrected.reserve(raw.size());
  for (const lodestone::Vec3& v : raw)
    p.corrected.push_back(project(lodestone::apply_calibration(c, v, lodestone::Correction::HeadingOnly), p.axes));
  if (fit->circle) {
    if (fit->circle->plane != plane) return p;
    p.before = PlotCircle{QPointF(fit->circle->centre.x(), fit->circle->centre.y()), fit->circle->radius_ut};
  } else {
    p.before = PlotCircle{project(c.offset, p.axes), c.field_ut};
  }
  p.after = PlotCircle{QPointF(0, 0), p.before->radius};
  return p;
}

int CoverageMap::empty() const {
  return static_cast<int>(std::count_if(cells.begin(), cells.end(), [](const CoverageCell& c) { return c.count == 0; }));
}

CoverageMap make_coverage(const lodestone::CalibrationResult* fit, int regions) {
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  CoverageMap map;
  std::vector<int> counts;
  if (fit) {
    map.kind = fit->quality.coverage;
    counts = fit->quality.region_counts;
  }
  if (map.kind == lodestone::CoverageKind::Circle) {
    const int n = static_cast<int>(counts.size());
    for (int k = 0; k < n; ++k)
      map.cells.push_back({k * kTwoPi / n, (k + 1) * kTwoPi / n, -1.0, 1.0, counts[static_cast<std::size_t>(k)]});
    return map;
  }
  const lodestone::SphereRegions partition(counts.empty() ? regions : static_cast<int>(counts.size()));
  const int total = partition.count();
  int before = 0;
  for (const int n : partition.zone_sizes()) {
    // Zone z-boundaries follow from equal areas: a zone of n regions spans 2 n / total in z.
    const double top = 1.0 - 2.0 * before / total, bottom = 1.0 - 2.0 * (before + n) / total;
    for (int k = 0; k < n; ++k) {
      const auto index = static_cast<std::size_t>(before + k);
      map.cells.push_back({k * kTwoPi / n, (k + 1) * kTwoPi / n, bottom, top, index < counts.size() ? counts[index] : 0});
    }
    before += n;
  }
  return map;
}

}  // namespace lodestone::models
