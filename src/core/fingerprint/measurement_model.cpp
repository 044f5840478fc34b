// Algorithm 1 in the log domain. The scan is written as one pass per component over contiguous
// columns so the compiler vectorises it; exp() is only taken for weights that can matter.
#include "fingerprint/measurement_model.h"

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
  const size_t n = db_.size();
  out.assign(n, 0.0);
  const double inv_two_var = 1.0 / (2.0 * params_.sigma_ut * params_.sigma_ut);
  for (Component c : comps_) {
    const double zc = value(z, c);
    if (!std::isfinite(zc))
      throw std::invalid_argument("the reading has no finite " + std::string(component_name(c)) +
                                  " component");
    const double* col = db_.column(c).data();
    double* o = out.data();
    for (size_t i = 0; i < n; ++i) {
      const double d = zc - col[i];
      o[i] -= d * d * inv_two_var;
    }
  }
}

size_t MeasurementModel::posterior(const ComponentValues& z, std::vector<double>& weights,
                                   const std::vector<char>* mask) const {
  if (db_.empty()) throw std::invalid_argument("the fingerprint database is empty");
  log_likelihood(z, weights);
  const size_t n = weights.size();
  const double neg_inf = -std::numeric_limits<double>::infinity();
  double best = neg_inf;
  size_t best_i = n;
  for (size_t i = 0; i < n; ++i) {
    double l = weights[i];
    // A fingerprint with a missing component (NaN) or a masked one can never be a candidate.
    if (!(l > neg_inf) || (mask && !(*mask)[i])) {
      weights[i] = neg_inf;
      continue;
    }
    if (l > best) {
      best = l;
      best_i = i;
    }
  }
  if (best_i == n) throw std::invalid_argument("no candidate fingerprint for this reading");
  double sum = 0.0;
  for (size_t i = 0; i < n; ++i) {
    const double d = weights[i] - best;
    const double w = d > -kCutoff ? std::exp(d) : 0.0;
    weights[i] = w;
    sum += w;
  }
  const double inv = 1.0 / sum;  // sum >= 1: the best term is exp(0)
  for (size_t i = 0; i < n; ++i) weights[i] *= inv;
  return best_i;
}

}  // namespace lodestone
