// The paper's Algorithm 1 (Sec. III-A) with the corrected Gaussian kernel
// p = exp(-(z - z_db)^2 / (2 sigma^2)), multiplied over the chosen components and evaluated in the
// log domain so that no reading (1e6 uT, NaN) can produce an all-zero or NaN posterior.
#pragma once

#include <optional>
#include <vector>

#include "fingerprint/fingerprint_db.h"

namespace lodestone {

struct MeasurementModelParams {
  ComponentSet components = ComponentSet::F;
  double sigma_ut = 2.0;  // paper, Sec. III-A: max std reported 2 m from an elevator
};

// What a localizer needs of a posterior besides the weights: the best fingerprint and the first
// and second moments of the fingerprint positions under the weights, taken about the best
// fingerprint's position (so large site coordinates do not cancel).
struct PosteriorMoments {
  size_t best = 0;
  double mean_dx = 0, mean_dy = 0;               // E[x - x_best], E[y - y_best]
  double e_dxdx = 0, e_dydy = 0, e_dxdy = 0;     // E[(x - x_best)^2], ...
};

class MeasurementModel {
 public:
  MeasurementModel(const FingerprintDb& db, MeasurementModelParams params);

  const std::vector<Component>& components() const { return comps_; }
  const MeasurementModelParams& params() const { return params_; }
  const FingerprintDb& db() const { return db_; }

  // log p(z | x_i) for every fingerprint i (up to a constant), written into out (resized).
  // Throws std::invalid_argument when the reading lacks a chosen component (NaN) or sigma <= 0.
  void log_likelihood(const ComponentValues& z, std::vector<double>& out) const;

  // Normalised posterior weights (uniform prior) over the candidates; candidates with mask[i] ==
  // false, and the excluded one, get weight 0. Returns the index of the maximum. Weights sum to 1.
  PosteriorMoments posterior(const ComponentValues& z, std::vector<double>& weights,
                             const std::vector<char>* mask = nullptr,
                             std::optional<size_t> exclude = std::nullopt) const;

 private:
  const FingerprintDb& db_;
  MeasurementModelParams params_;
  std::vector<Component> comps_;
};

}  // namespace lodestone
