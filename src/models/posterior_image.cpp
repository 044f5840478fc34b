// PosteriorImage: the lookup is the core cell map of the fingerprint indices, so the posterior cells
// line up exactly with the heatmap cells; render() is one pass over the pixels.
#include "posterior_image.h"

#include <array>
#include <cmath>
#include <exception>

#include "field/colormap.h"

namespace lodestone::models {

namespace {
constexpr int kPixelsPerCell = 4;  // enough for crisp cell edges when rooms are not on the grid
constexpr int kRampSteps = 256;
}  // namespace

void PosteriorImage::setSite(const lodestone::SiteData* site) {
  index_.clear();
  width_ = height_ = 0;
  rect_ = QRectF();
  if (!site || site->fingerprints.empty()) return;
  // Light copies carrying only the position and the index (exact in a float below 2^24).
  std::vector<lodestone::Fingerprint> cells(site->fingerprints.size());
  for (size_t i = 0; i < cells.size(); ++i) {
    cells[i].position = site->fingerprints[i].position;
    cells[i].mean[static_cast<int>(lodestone::Component::F)] = static_cast<double>(i);
  }
  lodestone::RasterParams params;
  params.metres_per_pixel = site->site.grid_cell_m / kPixelsPerCell;
  params.margin_m = site->site.grid_cell_m / 2.0;  // pixel edges then fall on cell edges
  lodestone::Raster r;
  try {
    r = lodestone::cell_raster(cells, site->site, lodestone::Component::F, params);
  } catch (const std::exception&) {
    return;  // too large or degenerate: no posterior layer rather than a wrong one
  }
  width_ = r.width;
  height_ = r.height;
  index_.resize(r.values.size());
  for (size_t p = 0; p < r.values.size(); ++p) index_[p] = std::isfinite(r.values[p]) ? static_cast<int>(r.values[p]) : -1;
  rect_ = QRectF(r.origin_x, r.origin_y, r.width * r.metres_per_pixel, r.height * r.metres_per_pixel);
}

QImage PosteriorImage::render(const std::vector<double>& weights, double log10Lo, double log10Hi) const {
  if (index_.empty()) return {};
  static const std::array<QRgb, kRampSteps> ramp = [] {
    std::array<QRgb, kRampSteps> out{};
    for (int i = 0; i < kRampSteps; ++i) {
      const lodestone::Rgba c = lodestone::viridis(static_cast<double>(i) / (kRampSteps - 1));
      out[static_cast<size_t>(i)] = qRgba(c.r, c.g, c.b, 255);
    }
    return out;
  }();
  // Colour per fingerprint first: a log per cell, not per pixel.
  const double span = log10Hi > log10Lo ? log10Hi - log10Lo : 1.0;
  std::vector<QRgb> colour(weights.size(), 0);
  for (size_t i = 0; i < weights.size(); ++i) {
    if (!(weights[i] > 0.0)) continue;
    const double t = (std::log10(weights[i]) - log10Lo) / span;
    if (t < 0.0) continue;
    colour[i] = ramp[static_cast<size_t>(std::lround(std::min(1.0, t) * (kRampSteps - 1)))];
  }
  QImage img(width_, height_, QImage::Format_ARGB32);
  for (int row = 0; row < height_; ++row) {
    auto* line = reinterpret_cast<QRgb*>(img.scanLine(row));
    const int* idx = index_.data() + static_cast<size_t>(row) * width_;
    for (int col = 0; col < width_; ++col) {
      const int i = idx[col];
      line[col] = i >= 0 && static_cast<size_t>(i) < colour.size() ? colour[static_cast<size_t>(i)] : 0;
    }
  }
  return img;
}

}  // namespace lodestone::models
