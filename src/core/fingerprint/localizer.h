// Position estimates from a posterior over fingerprints: the paper's equation (8) (weighted mean of
// all fingerprint positions), the maximum-a-posteriori cell and the weighted mean of the k best.
#pragma once

#include <optional>
#include <vector>

#include "fingerprint/measurement_model.h"

namespace lodestone {

enum class EstimateMethod { WeightedMean, Map, KBest };

struct LocalizerParams {
  MeasurementModelParams model;
  EstimateMethod method = EstimateMethod::WeightedMean;  // paper, equation (8)
  int k = 5;                                             // for KBest
};

struct Estimate {
  Point2 position;           // the estimate by the chosen method
  Point2 weighted_mean;      // equation (8)
  Point2 map_position;       // best fingerprint
  size_t map_index = 0;
  double map_weight = 0.0;
  double cov_xx = 0, cov_xy = 0, cov_yy = 0;  // weighted covariance of the positions, m^2
  int room = -1;             // room of the MAP fingerprint
  double best_log_likelihood = 0.0;  // how well the best fingerprint explains the reading
};

class Localizer {
 public:
  Localizer(const FingerprintDb& db, LocalizerParams params);

  // Throws std::invalid_argument for an empty database or a reading lacking a chosen component.
  // exclude: a fingerprint left out (leave-one-out); room: restrict to fingerprints in that room.
  Estimate locate(const ComponentValues& z, std::optional<size_t> exclude = std::nullopt,
                  int room = -1) const;
  const std::vector<double>& last_weights() const { return weights_; }
  const MeasurementModel& model() const { return model_; }

 private:
  const FingerprintDb& db_;
  LocalizerParams params_;
  MeasurementModel model_;
  mutable std::vector<double> weights_;
  mutable std::vector<char> mask_;
};

}  // namespace lodestone
