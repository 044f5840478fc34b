// Algorithm 1 in the log domain. The scan is written as one pass per component over contiguous
// columns so the compiler vectorises it; exp() is only taken for weights that can matter.
#include "fingerprint/measurement_model.h"

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace lodestone {

namespace {
// Weights below exp(-kCutoff) of the best one cannot change a double-precision sum of up to 10^6
// terms (e^-40 ~ 4e-18), so they are set to exactly 0 and exp() is skipped.
constexpr double kCutoff = 40.0;
}  // namespace

MeasurementModel::MeasurementModel(const FingerprintDb& db, MeasurementModelParams params)
    : db_(db), params_(params), comps_(components_for(params.components, db.has_tilt())) {
  if (!(params_.sigma_ut > 0.0) || !std::isfinite(params_.sigma_ut))
    throw std::invalid_argument("sigma must be a positive number of microtesla");
}

void MeasurementModel::log_likelihood(const ComponentValues& z, std::vector<double>& out) const {
  const Eigen::Index n = static_cast<Eigen::Index>(db_.size());
  out.resize(db_.size());
  Eigen::Map<Eigen::ArrayXd> l(out.data(), n);
  l.setZero();
  const double inv_two_var = 1.0 / (2.0 * params_.sigma_ut * params_.sigma_ut);
  for (Component c : comps_) {
    const double zc = value(z, c);
    if (!std::isfinite(zc))
      throw std::invalid_argument("the reading has no finite " + std::string(component_name(c)) +
                                  " component");
    const Eigen::Map<const Eigen::ArrayXd> col(db_.column(c).data(), n);
    l -= (col - zc).square() * inv_two_var;
  }
}

size_t MeasurementModel::posterior(const ComponentValues& z, std::vector<double>& weights,
                                   const std::vector<char>* mask, std::optional<size_t> exclude) const {
  if (db_.empty()) throw std::invalid_argument("the fingerprint database is empty");
  log_likelihood(z, weights);
  const Eigen::Index n = static_cast<Eigen::Index>(weights.size());
  Eigen::Map<Eigen::ArrayXd> w(weights.data(), n);
  const double neg_inf = -std::numeric_limits<double>::infinity();
  // A fingerprint with a missing component (NaN) or a masked one can never be a candidate.
  w = (w == w).select(w, neg_inf);
  if (mask)
    for (Eigen::Index i = 0; i < n; ++i)
      if (!(*mask)[static_cast<size_t>(i)]) w[i] = neg_inf;
  if (exclude && *exclude < weights.size()) w[static_cast<Eigen::Index>(*exclude)] = neg_inf;
  Eigen::Index best_i = 0;
  const double best = w.maxCoeff(&best_i);
  if (!(best > neg_inf)) throw std::invalid_argument("no candidate fingerprint for this reading");
  // Eigen's packet exp keeps this vectorised at the baseline ISA; far-off terms become exactly 0.
  w = (w - best > -kCutoff).select((w - best).exp(), 0.0);
  w /= w.sum();  // the sum is >= 1: the best term is exp(0)
  return static_cast<size_t>(best_i);
}

}  // namespace lodestone
