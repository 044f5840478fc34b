// Choosing a GP map's hyper-parameters from the database alone.
// 1. For each kernel (squared exponential, Matern 3/2) and each noise level of a fixed ladder, the
//    signal sd and length-scale maximise the marginal likelihood (exact GP on a few spatially
//    compact blocks of readings, their log likelihoods summed).
// 2. Those candidates are scored by cross-validation on the database itself: the readings of one
//    time segment of each walk (or one walk, with several) are predicted from the others, where
//    they lie near the others' readings, by the negative log predictive density. Readings of one
//    pass share errors white noise does not model (the recording's offset, its position drift),
//    so the likelihood alone picks too little noise and too short a length-scale; held-out
//    segments see those errors. The best-scoring candidate is the map's model.
// 3. Its predictive spread is calibrated on the same held-out readings, predicted by the map itself
//    built on the other folds: first its shape, by their likelihood (an extra white sd for what is
//    shared by a pass, and a position sd for the readings' position error, which costs most where
//    the field is steep), then its size, one factor on the whole predictive sd (within 1/2 .. 2,
//    shrinking as well as growing) that puts 95 % of them inside the 95 % interval. The factor is
//    applied to the signal and noise sd together, which leaves the mean unchanged.
#pragma once

#include <vector>

#include "gpmap/gp_model.h"
#include "gpmap/gp_observations.h"

namespace lodestone {

struct GpFitOptions {
  std::vector<GpKernel> kernels{GpKernel::SquaredExponential, GpKernel::Matern32};
  std::vector<double> noise_ladder_ut{0.25, 0.4, 0.6, 1.0, 1.5, 2.5, 4.0};
  int folds = 4;             // time segments per walk (or walks, when there are several)
  int block_points = 150;    // readings per likelihood block
  int max_blocks = 3;
  int cv_points = 400;       // held-out readings scored
  int cv_neighbours = 40;    // training readings each held-out one is predicted from
  double coverage = 0.95;    // the calibration target
};

struct GpCandidate {
  GpHyper hyper;
  double log_likelihood = 0.0;   // summed over the blocks
  double cv_nlpd = 0.0;          // mean negative log predictive density of the held-out readings
};

struct GpFit {
  GpHyper hyper;                 // the chosen model, calibration_sd and reading_sd set
  double log_likelihood = 0.0;
  double cv_nlpd = 0.0;
  double cv_rmse_ut = 0.0;
  double cv_coverage_before = 0.0;   // share of held-out readings in the 95 % interval, uncalibrated
  double cv_coverage_after = 0.0;    // the same, calibrated
  double calibration_scale = 1.0;    // the factor on the predictive sd (in hyper's signal and noise sd)
  int cv_points = 0;                 // held-out readings scored (0: too few to cross-validate)
  std::vector<GpCandidate> candidates;
};

// Throws GpError for input validate_gp_input refuses.
GpFit fit_gp(const GpInput& in, const GpFitOptions& opt = {});

}  // namespace lodestone
