// Trajectory error measures for SLAM evaluation: least-squares rigid 2-D alignment (rotation and
// translation, no scale; Umeyama 1991 restricted to the plane) and the absolute trajectory error.
#pragma once

#include <cstddef>
#include <vector>

#include "survey/geometry.h"

namespace lodestone {

struct RigidAlignment2D {
  double rotation_rad = 0.0;
  double tx = 0.0, ty = 0.0;
  double rmse_m = 0.0;   // after alignment: the absolute trajectory error
  std::size_t points = 0;
  Point2 apply(const Point2& p) const;
};

// The rotation and translation minimising sum |R est_i + t - truth_i|^2, with its RMSE. In the
// plane the optimal angle has a closed form (no SVD, no reflection case). Sizes must match and be
// non-zero (std::invalid_argument).
RigidAlignment2D align_rigid_2d(const std::vector<Point2>& est, const std::vector<Point2>& truth);

// RMSE of est against truth after align_rigid_2d.
double absolute_trajectory_error(const std::vector<Point2>& est, const std::vector<Point2>& truth);

}  // namespace lodestone
