// Hard- and soft-iron calibration: the axis-aligned (7-parameter) and the full (10-parameter, Li &
// Griffiths 2004 ellipsoid-specific) algebraic fits, each refined by Levenberg-Marquardt on the sphere distance.
#pragma once

#include <cstddef>
#include <span>

#include "calibration/fit_result.h"

namespace lodestone {

inline constexpr std::size_t kAxisEllipsoidMinSamples = 100;  // MotionCal's 7-element minimum (notes A3)
inline constexpr std::size_t kEllipsoidMinSamples = 150;      // MotionCal's 10-element minimum (notes A3)

// Quadric a x^2 + b y^2 + c z^2 + 2p x + 2q y + 2r z + d = 0: the eigenvector of the smallest
// eigenvalue of the 7x7 scatter matrix (AN4246's 7-element method). The matrix is diagonal.
FitResult fit_axis_ellipsoid(std::span<const Vec3> points, const FitOptions& options = {});

// Quadric v = (a, b, c, f, g, h, p, q, r, d) of a x^2 + b y^2 + c z^2 + 2f yz + 2g xz + 2h xy + 2p x + 2q y
// + 2r z + d = 0 under k J - I^2 = 1 with k = 4 (I = a+b+c, J = ab+bc+ca-f^2-g^2-h^2), solved as
// the generalized eigenproblem of the 6+4 split scatter matrix. k = 4 guarantees an ellipsoid when
// the short axis is at least half the long one, far beyond any magnetometer's soft iron.
// The matrix is symmetric positive definite with det 1, so field_ut keeps the volume of the ellipsoid.
FitResult fit_ellipsoid(std::span<const Vec3> points, const FitOptions& options = {});

}  // namespace lodestone
