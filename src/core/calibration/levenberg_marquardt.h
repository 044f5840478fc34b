// A small dense Levenberg-Marquardt minimiser for the geometric refinement of the calibration fits:
// P parameters (fixed at compile time), one residual per sample, normal equations accumulated per row.
#pragma once

#include <cmath>
#include <cstddef>

#include <Eigen/Cholesky>
#include <Eigen/Core>

namespace lodestone {

struct LmOptions {
  int max_iterations = 50;          // ours: the algebraic start is close, 5-15 iterations are typical
  double initial_lambda = 1e-3;     // Marquardt's damping of diag(J^T J), a common default
  double relative_tolerance = 1e-12;  // stop when the cost or the step changes less than this
};

template <int P>
struct LmReport {
  int iterations = 0;
  bool converged = false;
  double initial_cost = 0.0;      // sum of squared residuals at the start
  double final_cost = 0.0;
  Eigen::Matrix<double, P, P> jtj = Eigen::Matrix<double, P, P>::Zero();  // at the solution, for covariances
};

// Minimises sum_i r_i(x)^2. `row(i, x, r, g)` sets the residual r_i and its gradient g = dr_i/dx.
// The row-wise form keeps memory at P x P whatever the number of samples, which is what makes a
// 1,000-sample refinement cost well under a millisecond.
template <int P, class RowFn>
LmReport<P> levenberg_marquardt(Eigen::Matrix<double, P, 1>& x, std::size_t n, RowFn&& row,
                                const LmOptions& options = {}) {
  using VecP = Eigen::Matrix<double, P, 1>;
  using MatP = Eigen::Matrix<double, P, P>;
  const auto accumulate = [&](const VecP& p, MatP& jtj, VecP& jtr) {
    jtj.setZero();
    jtr.setZero();
    double cost = 0.0;
    double r = 0.0;
    VecP g;
    for (std::size_t i = 0; i < n; ++i) {
      row(i, p, r, g);
      jtj.noalias() += g * g.transpose();
      jtr.noalias() += g * r;
      cost += r * r;
    }
    return cost;
  };

  LmReport<P> report;
  MatP jtj;
  VecP jtr;
  double cost = accumulate(x, jtj, jtr);
  report.initial_cost = cost;
  double lambda = options.initial_lambda;
  MatP trial_jtj;
  VecP trial_jtr;
  for (int it = 0; it < options.max_iterations && std::isfinite(cost); ++it) {
    report.iterations = it + 1;
    MatP a = jtj;
    // Marquardt scaling (damp each parameter by its own curvature) with a floor so a parameter the
    // data barely touch still gets a bounded step.
    const double floor = 1e-12 * (jtj.diagonal().maxCoeff() + 1e-300);
    for (int k = 0; k < P; ++k) a(k, k) += lambda * std::max(jtj(k, k), floor);
    const VecP step = a.ldlt().solve(-jtr);
    if (!step.allFinite()) break;
    const VecP trial = x + step;
    const double trial_cost = accumulate(trial, trial_jtj, trial_jtr);
    if (std::isfinite(trial_cost) && trial_cost < cost) {
      const double decrease = cost - trial_cost;
      x = trial;
      cost = trial_cost;
      jtj = trial_jtj;
      jtr = trial_jtr;
      lambda = std::max(lambda * 0.1, 1e-12);
      if (decrease <= options.relative_tolerance * (cost + 1e-300) ||
          step.norm() <= options.relative_tolerance * (x.norm() + 1e-300)) {
        report.converged = true;
        break;
      }
    } else {
      lambda *= 10.0;
      // No downhill step even with heavy damping: the current point is a minimum to working precision.
      if (lambda > 1e10) {
        report.converged = true;
        break;
      }
    }
  }
  report.final_cost = cost;
  report.jtj = jtj;
  return report;
}

}  // namespace lodestone
