// Turning a posterior into position estimates (equation (8), MAP, k best) with a covariance.
#include "fingerprint/localizer.h"

#include <algorithm>
#include <numeric>
#include <stdexcept>

namespace lodestone {

Localizer::Localizer(const FingerprintDb& db, LocalizerParams params)
    : db_(db), params_(params), model_(db, params.model) {
  if (params_.k < 1) throw std::invalid_argument("k must be at least 1");
}

Estimate Localizer::locate(const ComponentValues& z, std::optional<size_t> exclude, int room) const {
  if (db_.empty()) throw std::invalid_argument("the fingerprint database is empty");
  const std::vector<char>* mask = nullptr;
  if (room >= 0) {
    mask_.resize(db_.size());
    for (size_t i = 0; i < db_.size(); ++i) mask_[i] = db_.room(i) == room;
    mask = &mask_;
  }
  Estimate e;
  const PosteriorMoments m = model_.posterior(z, weights_, mask, exclude);
  e.map_index = m.best;
  e.map_weight = weights_[e.map_index];
  e.map_position = db_.position(e.map_index);
  e.room = db_.room(e.map_index);
  // Equation (8) and the weighted covariance.
  e.weighted_mean = {e.map_position.x + m.mean_dx, e.map_position.y + m.mean_dy};
  e.cov_xx = std::max(0.0, m.e_dxdx - m.mean_dx * m.mean_dx);
  e.cov_yy = std::max(0.0, m.e_dydy - m.mean_dy * m.mean_dy);
  e.cov_xy = m.e_dxdy - m.mean_dx * m.mean_dy;
  {
    // Best log-likelihood, recomputed for the winner only (the posterior is normalised).
    double l = 0;
    const double inv_two_var = 1.0 / (2.0 * params_.model.sigma_ut * params_.model.sigma_ut);
    for (Component c : model_.components()) {
      const double d = value(z, c) - db_.value(e.map_index, c);
      l -= d * d * inv_two_var;
    }
    e.best_log_likelihood = l;
  }

  switch (params_.method) {
    case EstimateMethod::WeightedMean: e.position = e.weighted_mean; break;
    case EstimateMethod::Map: e.position = e.map_position; break;
    case EstimateMethod::KBest: {
      const size_t k = std::min<size_t>(static_cast<size_t>(params_.k), weights_.size());
      std::vector<size_t> idx(weights_.size());
      std::iota(idx.begin(), idx.end(), 0);
      std::partial_sort(idx.begin(), idx.begin() + static_cast<long>(k), idx.end(),
                        [this](size_t a, size_t b) { return weights_[a] > weights_[b]; });
      double sw = 0, sx = 0, sy = 0;
      for (size_t j = 0; j < k; ++j) {
        const double w = weights_[idx[j]];
        sw += w;
        sx += w * db_.x(idx[j]);
        sy += w * db_.y(idx[j]);
      }
      e.position = sw > 0 ? Point2{sx / sw, sy / sw} : e.map_position;
      break;
    }
  }
  return e;
}

}  // namespace lodestone
