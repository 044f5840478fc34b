#include "gpmap/gp_exact.h"

#include <cmath>
#include <limits>
#include <numbers>

namespace lodestone {

namespace {

Eigen::MatrixXd covariance_matrix(const std::vector<GpObservation>& obs, const GpHyper& h) {
  const Eigen::Index n = static_cast<Eigen::Index>(obs.size());
  Eigen::MatrixXd k(n, n);
  const double nv = h.noise_sd_ut * h.noise_sd_ut;
  for (Eigen::Index i = 0; i < n; ++i) {
    k(i, i) = gp_covariance(h, 0.0) + nv + obs[i].extra_var;
    for (Eigen::Index j = 0; j < i; ++j)
      k(i, j) = gp_covariance(h, std::hypot(obs[i].x - obs[j].x, obs[i].y - obs[j].y));
  }
  return k;  // lower triangle filled; LLT reads only that
}

}  // namespace

ExactGp::ExactGp(std::vector<GpObservation> obs, const GpHyper& h) : obs_(std::move(obs)), hyper_(h) {
  llt_.compute(covariance_matrix(obs_, h));
  if (llt_.info() != Eigen::Success) throw GpError("the GP covariance is not positive definite");
  resid_.resize(static_cast<Eigen::Index>(obs_.size()));
  for (size_t i = 0; i < obs_.size(); ++i) resid_[static_cast<Eigen::Index>(i)] = obs_[i].value - h.mean_ut;
  alpha_ = llt_.solve(resid_);
}

GpPrediction ExactGp::predict(double x, double y) const {
  Eigen::VectorXd ks(static_cast<Eigen::Index>(obs_.size()));
  GpPrediction p;
  for (size_t i = 0; i < obs_.size(); ++i) {
    const Eigen::Index k = static_cast<Eigen::Index>(i);
    const double dx = x - obs_[i].x, dy = y - obs_[i].y, r = std::hypot(dx, dy);
    ks[k] = gp_covariance(hyper_, r);
    const double w = alpha_[k] * gp_covariance_slope(hyper_, r);   // the mean's gradient
    p.grad_x += w * dx;
    p.grad_y += w * dy;
  }
  p.mean_ut = hyper_.mean_ut + ks.dot(alpha_);
  llt_.matrixL().solveInPlace(ks);
  p.sd_ut = std::sqrt(std::max(0.0, gp_covariance(hyper_, 0.0) - ks.squaredNorm()));
  return p;
}

double gp_reading_var(const GpHyper& h, const GpPrediction& p) {
  const double d2 = h.position_sd_m * h.position_sd_m;
  return p.sd_ut * p.sd_ut + h.reading_noise_var() + d2 * (p.grad_x * p.grad_x + p.grad_y * p.grad_y);
}

double ExactGp::log_marginal_likelihood() const {
  const auto& l = llt_.matrixL();
  const Eigen::VectorXd v = l.solve(resid_);
  double logdet = 0.0;
  const Eigen::MatrixXd& m = llt_.matrixLLT();
  for (Eigen::Index i = 0; i < m.rows(); ++i) logdet += std::log(m(i, i));
  return -0.5 * v.squaredNorm() - logdet - 0.5 * static_cast<double>(m.rows()) * std::log(2.0 * std::numbers::pi);
}

double gp_log_marginal_likelihood(const std::vector<GpObservation>& obs, const GpHyper& h) {
  try {
    return ExactGp(obs, h).log_marginal_likelihood();
  } catch (const GpError&) {
    return -std::numeric_limits<double>::infinity();
  }
}

}  // namespace lodestone
