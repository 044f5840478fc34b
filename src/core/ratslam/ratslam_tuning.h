// The paper's tuning protocol (Sec. IV-B): run a parameter grid over several walks, choose on all
// but one and check on the one left out, for every walk in turn; the held-out building is separate.
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "io/json_reader.h"
#include "ratslam/ratslam.h"

namespace lodestone {

// One axis of the grid: a parameter named "section.key" (as in the params JSON) and its values.
struct GridAxis {
  std::string key;
  std::vector<JsonValue> values;
};

// {"local_view.components":["xyz","hz"],"pose_cells.cell_size_m":[0.25,0.5,1.0]}. IoError
// BadFormat for a syntax error, a key that is not "section.key", an empty list, or (when the
// grid is expanded) a value the parameter loader rejects.
std::vector<GridAxis> parse_grid_json(std::string_view text, std::string_view source);
// The grid used for this project's report: view components x sequence length x cell size.
std::vector<GridAxis> default_grid();
// Every combination applied on top of `base`, first axis slowest; labels like "cell_size_m=0.5 components=hz".
std::vector<RatSlamParams> expand_grid(const RatSlamParams& base, const std::vector<GridAxis>& grid,
                                       std::vector<std::string>* labels = nullptr);

struct TuningWalk {
  std::string name;
  const Walk* walk = nullptr;  // needs ground truth per sample
};

// Odometry for a walk under a parameter set and seed (e.g. truth-noise odometry).
using OdometryFactory = std::function<Odometry(const Walk&, const RatSlamParams&, std::uint64_t seed)>;

struct TuningResult {
  std::vector<std::string> labels;
  std::vector<RatSlamParams> candidates;
  // [candidate][walk]: mean over seeds of ATE(RatSLAM) / ATE(odometry); below 1 is an improvement.
  std::vector<std::vector<double>> score;
  std::vector<std::vector<double>> ate_ratslam_m, ate_odometry_m;  // means over seeds
  struct Fold {
    std::size_t held_out = 0;   // walk index
    std::size_t chosen = 0;     // candidate with the best mean score on the other walks
    double train_score = 0.0;
    double check_score = 0.0;   // the chosen candidate's score on the held-out walk
  };
  std::vector<Fold> folds;
  std::size_t chosen = 0;       // best mean score over all walks (each walk trains in n-1 folds)
  double cross_validated_score = 0.0;  // mean of the folds' check scores: the honest estimate
};

// Needs at least two walks. `seeds` odometry realisations per walk (seeds 1..n) are averaged so
// the choice does not follow one noise draw.
TuningResult tune_ratslam(const RatSlamParams& base, const std::vector<GridAxis>& grid,
                          const std::vector<TuningWalk>& walks, const OdometryFactory& odometry, int seeds);

}  // namespace lodestone
