// PosteriorImage: the posterior over the fingerprints as an image in site metres, each fingerprint
// filling its grid cell (as the heatmap's cell map), coloured with viridis over log10(weight).
#pragma once

#include <vector>

#include <QImage>
#include <QRectF>

#include "field/field_raster.h"
#include "survey/project.h"

namespace lodestone::models {

class PosteriorImage {
 public:
  // Builds the pixel -> fingerprint lookup once per site; fingerprint i is row i of the site's
  // FingerprintDb (the database keeps the survey order). A site without fingerprints clears it.
  void setSite(const lodestone::SiteData* site);

  // Colours pixel p with viridis((log10 w_i - lo) / (hi - lo)) for its fingerprint i; weights below
  // 10^lo (and zero weights) stay transparent so the plan shows where the device cannot be.
  QImage render(const std::vector<double>& weights, double log10Lo, double log10Hi) const;
  QRectF siteRect() const { return rect_; }  // image extent in site metres, top() = min y
  bool empty() const { return index_.empty(); }

 private:
  std::vector<int> index_;  // per pixel, row 0 at the top: fingerprint index or -1
  int width_ = 0, height_ = 0;
  QRectF rect_;
};

}  // namespace lodestone::models
