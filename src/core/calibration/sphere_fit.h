// Hard-iron calibration from a free rotation: the 4-parameter sphere fit (offset V and field
// strength B, W = I), linear least squares then Levenberg-Marquardt on the distance to the sphere.
#pragma once

#include <cstddef>
#include <span>

#include "calibration/fit_result.h"

namespace lodestone {

inline constexpr std::size_t kSphereMinSamples = 40;  // MotionCal's 4-element minimum (AN4246, notes A3)

// Throws CalibrationError (TooFewSamples, NonFinite, StuckAxis, Planar, NotEllipsoid, IllConditioned).
FitResult fit_sphere(std::span<const Vec3> points, const FitOptions& options = {});

}  // namespace lodestone
