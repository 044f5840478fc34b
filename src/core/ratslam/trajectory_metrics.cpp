// Closed-form planar alignment: with centred point sets, the best angle is atan2 of the summed
// cross and dot products, and the translation maps the estimate's centroid onto the truth's.
#include "ratslam/trajectory_metrics.h"

#include <cmath>
#include <stdexcept>

namespace lodestone {

Point2 RigidAlignment2D::apply(const Point2& p) const {
  const double c = std::cos(rotation_rad), s = std::sin(rotation_rad);
  return {c * p.x - s * p.y + tx, s * p.x + c * p.y + ty};
}

RigidAlignment2D align_rigid_2d(const std::vector<Point2>& est, const std::vector<Point2>& truth) {
  if (est.size() != truth.size() || est.empty())
    throw std::invalid_argument("rigid alignment needs two equally long, non-empty trajectories");
  const double n = static_cast<double>(est.size());
  double mex = 0, mey = 0, mtx = 0, mty = 0;
  for (size_t i = 0; i < est.size(); ++i) {
    mex += est[i].x;
    mey += est[i].y;
    mtx += truth[i].x;
    mty += truth[i].y;
  }
  mex /= n;
  mey /= n;
  mtx /= n;
  mty /= n;
  double dot = 0, cross = 0;
  for (size_t i = 0; i < est.size(); ++i) {
    const double ex = est[i].x - mex, ey = est[i].y - mey;
    const double tx = truth[i].x - mtx, ty = truth[i].y - mty;
    dot += ex * tx + ey * ty;
    cross += ex * ty - ey * tx;
  }
  RigidAlignment2D a;
  a.rotation_rad = (dot == 0 && cross == 0) ? 0.0 : std::atan2(cross, dot);
  const double c = std::cos(a.rotation_rad), s = std::sin(a.rotation_rad);
  a.tx = mtx - (c * mex - s * mey);
  a.ty = mty - (s * mex + c * mey);
  double se = 0;
  for (size_t i = 0; i < est.size(); ++i) {
    const Point2 p = a.apply(est[i]);
    se += (p.x - truth[i].x) * (p.x - truth[i].x) + (p.y - truth[i].y) * (p.y - truth[i].y);
  }
  a.rmse_m = std::sqrt(se / n);
  a.points = est.size();
  return a;
}

double absolute_trajectory_error(const std::vector<Point2>& est, const std::vector<Point2>& truth) {
  return align_rigid_2d(est, truth).rmse_m;
}

}  // namespace lodestone
