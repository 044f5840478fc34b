// Rasters of a field component over a site, for heatmaps: a cell map (each fingerprint's value
// fills its grid cell, as in the paper's Figure 7) and an inverse-distance-weighted map masked to
// the surveyed area. Values are uT; NaN marks "no data" (drawn transparent or slashed).
#pragma once

#include <unordered_map>
#include <vector>

#include "fingerprint/fingerprint.h"
#include "survey/site.h"

namespace lodestone {

struct Raster {
  int width = 0, height = 0;             // pixels
  double origin_x = 0, origin_y = 0;     // site metres of the bottom-left corner
  double metres_per_pixel = 0.1;
  std::vector<float> values;             // row-major, row 0 at the TOP (image order)
  float at(int col, int row) const { return values[static_cast<size_t>(row) * width + col]; }
  // Site coordinates of the centre of pixel (col, row).
  Point2 centre(int col, int row) const;
  double min_value() const;              // over finite values; NaN when none
  double max_value() const;
};

struct RasterParams {
  double metres_per_pixel = 0.1;
  double margin_m = 0.5;                 // around the fingerprints' bounding box
  double idw_power = 2.0;
  double idw_radius_m = 2.0;             // pixels farther than this from every fingerprint stay NaN
  bool mask_to_rooms = true;             // when the site has rooms, pixels outside all rooms stay NaN
};

// The pixel grid every raster of these fingerprints and rooms uses (margin around both), all NaN.
// Throws std::invalid_argument when there is nothing to draw or the raster would be too large.
Raster empty_raster(const std::vector<Fingerprint>& fps, const Site& site, const RasterParams& params);
// True for a pixel centre no map draws: inside an obstacle, or outside every room (mask_to_rooms).
bool masked_out(const Site& site, const RasterParams& params, const Point2& c);

// Cell map: each pixel takes the value of the fingerprint whose cell (site.grid_cell_m square
// centred on it) contains it.
Raster cell_raster(const std::vector<Fingerprint>& fps, const Site& site, Component c,
                   const RasterParams& params);
// Inverse-distance weighting at single points: NaN beyond radius_m of every fingerprint.
class IdwInterpolator {
 public:
  IdwInterpolator(const std::vector<Fingerprint>& fps, Component c, double power, double radius_m);
  double value_at(const Point2& p) const;

 private:
  long long key(double x, double y) const;
  double radius_, power_;
  std::vector<Point2> pts_;
  std::vector<double> vals_;
  std::unordered_map<long long, std::vector<size_t>> buckets_;
};

// Inverse-distance-weighted interpolation, masked (never extrapolated past idw_radius_m).
Raster idw_raster(const std::vector<Fingerprint>& fps, const Site& site, Component c,
                  const RasterParams& params);

// The length of a map's scale bar: the largest 1, 2 or 5 x 10^k metres not above a fifth of the
// map's width (at least 1 m), so the bar is a round number of about the same share of any map.
double scale_bar_length_m(double map_width_m);

}  // namespace lodestone
