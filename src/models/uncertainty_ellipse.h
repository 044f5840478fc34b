// The uncertainty ellipse of a 2-D position estimate from its weighted covariance (eigen-
// decomposition of the 2x2 matrix), scaled to a chosen probability mass for drawing.
#pragma once

#include <algorithm>
#include <cmath>

namespace lodestone::models {

// Mahalanobis radius holding 95 % of a 2-D Gaussian: sqrt(chi2(0.95, 2 dof)) = sqrt(5.991).
inline constexpr double kEllipse95 = 2.4477;

struct UncertaintyEllipse {
  double semiMajor = 0.0;  // metres
  double semiMinor = 0.0;  // metres
  double angleRad = 0.0;   // of the major axis, counter-clockwise from site +x (y up)
};

// cov = [[xx, xy], [xy, yy]] in m^2; scale multiplies the standard deviations (kEllipse95 for 95 %).
// A matrix that rounding made slightly indefinite is treated as flat along that axis.
inline UncertaintyEllipse ellipseFromCovariance(double xx, double xy, double yy, double scale) {
  const double mean = 0.5 * (xx + yy);
  const double half = std::hypot(0.5 * (xx - yy), xy);
  UncertaintyEllipse e;
  e.semiMajor = scale * std::sqrt(std::max(0.0, mean + half));
  e.semiMinor = scale * std::sqrt(std::max(0.0, mean - half));
  e.angleRad = 0.5 * std::atan2(2.0 * xy, xx - yy);
  return e;
}

}  // namespace lodestone::models
