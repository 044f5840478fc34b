// A GP field map that scales: the plane is cut into square tiles (2 length-scales a side); each
// tile's field is the reduced-rank Hilbert-space GP (Solin and Sarkka's Laplacian eigenfunctions on
// a box 4.5 length-scales around the tile centre) fitted to the readings within 2.5 length-scales
// of the tile, so cost grows linearly with the readings and the area, not with their cube. The
// prior variance the truncated basis leaves out is added back, so far from data the map says the
// prior's sd, and near data it agrees with the exact GP (tests/core/gpmap compare the two).
#pragma once

#include <vector>

#include <Eigen/Core>

#include "gpmap/gp_exact.h"
#include "gpmap/gp_model.h"
#include "gpmap/gp_observations.h"
#include "survey/geometry.h"

namespace lodestone {

class GpFieldMap {
 public:
  GpFieldMap() = default;
  // Throws GpError for input validate_gp_input refuses.
  GpFieldMap(const GpInput& in, const GpHyper& h);

  GpPrediction predict(double x, double y) const;
  // sd of a new reading at a point whose field prediction is p.
  double reading_sd(const GpPrediction& p) const;
  // Predictions at many points, tile by tile (much faster than one predict() each); with_sd false
  // leaves the sd at 0.
  std::vector<GpPrediction> predict_many(const std::vector<Point2>& pts, bool with_sd = true) const;

  const GpHyper& hyper() const { return hyper_; }
  Component component() const { return component_; }
  size_t observation_count() const { return observations_; }
  // Bounding box of the readings the map was built from.
  const Bounds& data_bounds() const { return bounds_; }
  int basis_size() const { return static_cast<int>(freq_.size()); }
  size_t tile_count() const { return tiles_.size(); }

 private:
  struct Tile {
    bool empty = true;
    double cx = 0, cy = 0;              // centre of the tile (and of its basis box)
    Eigen::VectorXd w;                  // posterior mean of the basis weights
    Eigen::MatrixXf l;                  // Cholesky factor of the weights' posterior precision
  };
  // Basis values at (x, y) for the box centred at (cx, cy); out sized basis_size().
  void basis(double x, double y, double cx, double cy, double* out) const;
  int tile_index(double x, double y) const;   // -1 outside the tiled area
  void fit_tile(Tile& t, const std::vector<const GpObservation*>& obs) const;
  GpPrediction predict_in(const Tile& t, const double* phi) const;

  GpHyper hyper_;
  Component component_ = Component::F;
  size_t observations_ = 0;
  Bounds bounds_;
  double tile_m_ = 1.0, half_box_m_ = 1.0;
  double x0_ = 0, y0_ = 0;                // lower-left corner of tile (0, 0)
  int nx_ = 0, ny_ = 0, n_per_axis_ = 0;
  std::vector<std::pair<int, int>> freq_; // (n1, n2) of each basis function
  Eigen::VectorXd prior_var_;             // S(sqrt(lambda_j)) of each
  std::vector<Tile> tiles_;
};

}  // namespace lodestone
