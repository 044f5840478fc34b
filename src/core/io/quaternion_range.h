// Quaternions read from files may hold any finite numbers. Eigen's norm() and normalized() square
// the components, which overflows to inf from about 1e154 on, and normalized() then returns all
// zeros: not a rotation. Scaling by the largest component first keeps the direction.
#pragma once

#include <cmath>

#include <Eigen/Geometry>

namespace lodestone {

// q itself when its squared norm is finite (so ordinary values are untouched, bit for bit), else q
// divided by its largest component's magnitude.
inline Eigen::Quaterniond with_finite_norm(Eigen::Quaterniond q) {
  if (!std::isfinite(q.squaredNorm())) q.coeffs() /= q.coeffs().cwiseAbs().maxCoeff();
  return q;
}

}  // namespace lodestone
