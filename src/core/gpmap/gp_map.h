// A GP field map that scales: the plane is cut into square tiles (2 length-scales a side); each
// tile's field is the reduced-rank Hilbert-space GP (Solin and Sarkka's Laplacian eigenfunctions on
// a box 4.5 length-scales around the tile centre) fitted to the readings within 2.5 length-scales
// of the tile, so cost grows linearly with the readings and the area, not with their cube.
// The basis keeps the spectrum below gp_frequency_cutoff(). For the squared exponential that is
// 99.8 % of the prior variance and the rest is added back to the sd. The Matern 3/2's spectrum
// falls only as omega^-5: the basis keeps 96.5 %, and added back the rest would be a floor under
// the sd everywhere (0.19 signal sd; 2 uT on a strong field where the exact GP says 0.7 near data)
// while its mean would miss the short-range structure. So for it the left-out part is a residual
// field of its own: noise to the basis fit (its marginal variance at each reading), and a
// short-range GP (a Matern 3/2 whose spectrum is flat up to the cutoff, with the left-out variance
// at each point) predicted from the nearest readings' residuals from the basis mean (a
// full-scale approximation, Sang and Huang 2012, made local). Far from data the map says the
// prior's sd; near data it agrees with the exact GP in mean and sd (tests/core/gpmap compare them).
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
  // sd of a new reading at a point whose field prediction is p: the field's, the reading's noise,
  // and its position error through the field's gradient (GpHyper::position_sd_m).
  double reading_sd(const GpPrediction& p) const;
  // Predictions at many points, tile by tile (much faster than one predict() each); with_sd false
  // leaves the sd and the gradient at 0.
  std::vector<GpPrediction> predict_many(const std::vector<Point2>& pts, bool with_sd = true) const;

  const GpHyper& hyper() const { return hyper_; }
  Component component() const { return component_; }
  size_t observation_count() const { return observations_; }
  // Bounding box of the readings the map was built from.
  const Bounds& data_bounds() const { return bounds_; }
  int basis_size() const { return static_cast<int>(freq_.size()); }
  size_t tile_count() const { return tiles_.size(); }
  // Length-scale of the residual GP (m); 0 when the left-out variance is only added back.
  double residual_length_scale() const { return resid_l_; }

 private:
  struct Tile {
    bool empty = true;
    double cx = 0, cy = 0;              // centre of the tile (and of its basis box)
    Eigen::VectorXd w;                  // posterior mean of the basis weights
    Eigen::MatrixXf l;                  // Cholesky factor of the weights' posterior precision
  };
  // A database reading as the residual GP sees it.
  struct Reading {
    double x = 0, y = 0;
    double resid = 0;       // value minus the basis mean of its tile
    double noise_var = 0;   // white noise plus its extra_var
    double missing = 0;     // left-out prior variance at it
  };
  struct Residual {
    double mean = 0, var = 0, grad_x = 0, grad_y = 0;
  };
  // Basis values at (x, y) for the box centred at (cx, cy); out sized basis_size(); with dx and dy
  // also their derivatives along x and y.
  void basis(double x, double y, double cx, double cy, double* out, double* dx = nullptr,
             double* dy = nullptr) const;
  int tile_index(double x, double y) const;   // -1 outside the tiled area
  // Prior variance of the field that the basis values phi leave out.
  double missing_var(const double* phi) const;
  void fit_tile(Tile& t, const std::vector<const GpObservation*>& obs) const;
  // The residual GP at (x, y) from the nearest readings, given the left-out variance there.
  Residual residual(double x, double y, double missing) const;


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
  // The residual GP (resid_l_ > 0): the readings, bucketed on a grid of cells one reach wide.
  double resid_l_ = 0.0;
  std::vector<Reading> readings_;
  double rx0_ = 0, ry0_ = 0, rcell_ = 1.0;
  int rnx_ = 0, rny_ = 0;
  std::vector<unsigned> rstart_, ritems_;   // cell c holds ritems_[rstart_[c] .. rstart_[c + 1])
};

}  // namespace lodestone
