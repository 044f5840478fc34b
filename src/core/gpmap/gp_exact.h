// The dense ("exact") GP: an n x n Cholesky factor of the covariance of the observations. Used for
// the marginal likelihood of the hyper-parameters (on blocks of a few hundred readings), for the
// local predictions of the cross-validation, and as the reference the reduced-rank map is tested
// and benchmarked against. O(n^3) to build, O(n^2) per predicted variance.
#pragma once

#include <vector>

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include "gpmap/gp_model.h"
#include "gpmap/gp_observations.h"

namespace lodestone {

struct GpPrediction {
  double mean_ut = 0.0;
  double sd_ut = 0.0;   // of the field itself; a new reading adds GpHyper::reading_noise_var()
  // Gradient of the predicted mean (uT/m): with GpHyper::position_sd_m, what a reading's position
  // error costs there.
  double grad_x = 0.0, grad_y = 0.0;
};

// Variance of a new reading at a point whose field prediction is p (uT^2): the field's, the
// reading's noise, and its position error through the field's gradient.
double gp_reading_var(const GpHyper& h, const GpPrediction& p);

class ExactGp {
 public:
  // Throws GpError when the covariance is not positive definite (zero noise and repeated points).
  ExactGp(std::vector<GpObservation> obs, const GpHyper& h);
  GpPrediction predict(double x, double y) const;
  // log p(y | hyper), the Gaussian marginal likelihood of the observations.
  double log_marginal_likelihood() const;
  const GpHyper& hyper() const { return hyper_; }

 private:
  std::vector<GpObservation> obs_;
  GpHyper hyper_;
  Eigen::LLT<Eigen::MatrixXd> llt_;
  Eigen::VectorXd alpha_;   // K^-1 (y - mean)
  Eigen::VectorXd resid_;
};

// log p(y | hyper) of the observations, or -infinity when the covariance cannot be factored.
double gp_log_marginal_likelihood(const std::vector<GpObservation>& obs, const GpHyper& h);

}  // namespace lodestone
