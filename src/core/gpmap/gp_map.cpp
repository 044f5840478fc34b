#include "gpmap/gp_map.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include <Eigen/Cholesky>

namespace lodestone {

namespace {
constexpr double kTileScales = 2.0;     // tile side, in length-scales
constexpr double kMarginScales = 2.5;   // readings this far beyond the tile are used
constexpr double kPadScales = 1.0;      // basis box beyond the readings (the Dirichlet boundary)
constexpr double kMaxTilesPerAxis = 1000;
constexpr int kMaxPerAxis = 60;         // frequencies per axis: at most ~2,800 basis functions a tile
}  // namespace

GpFieldMap::GpFieldMap(const GpInput& in, const GpHyper& h) : hyper_(h), component_(in.component) {
  validate_gp_input(in);
  if (!(h.length_scale_m > 0) || !(h.signal_sd_ut > 0) || !std::isfinite(h.mean_ut))
    throw GpError("GP hyper-parameters must be positive and finite");
  observations_ = in.obs.size();
  for (const auto& o : in.obs) bounds_.extend({o.x, o.y});

  const double l = h.length_scale_m;
  // A tile never smaller than the floor needs: cap the tile count per axis (a long length-scale
  // over a huge floor would be capped by the basis anyway).
  tile_m_ = std::max(kTileScales * l, std::max(bounds_.width(), bounds_.height()) / kMaxTilesPerAxis);
  half_box_m_ = tile_m_ / 2 + (kMarginScales + kPadScales) * l;
  const double wmax = gp_frequency_cutoff(h);
  const double step = std::numbers::pi / (2.0 * half_box_m_);   // sqrt(lambda) per unit of n
  n_per_axis_ = std::max(1, static_cast<int>(std::ceil(wmax / step)));
  // Only when the tiles had to grow (a length-scale tiny against the floor) is this exceeded.
  if (n_per_axis_ > kMaxPerAxis)
    throw GpError("the fitted length-scale (" + std::to_string(l) + " m) is too short to map a floor of " +
                  std::to_string(std::max(bounds_.width(), bounds_.height())) + " m");
  for (int a = 1; a <= n_per_axis_; ++a)
    for (int b = 1; b <= n_per_axis_; ++b)
      if (step * step * (a * a + b * b) <= wmax * wmax) freq_.emplace_back(a, b);
  prior_var_.resize(static_cast<Eigen::Index>(freq_.size()));
  for (size_t j = 0; j < freq_.size(); ++j) {
    const double w = step * std::hypot(freq_[j].first, freq_[j].second);
    prior_var_[static_cast<Eigen::Index>(j)] = gp_spectral_density(h, w);
  }

  // Tiles over the data's box plus one margin, so predictions just beyond the last reading still
  // come from a tile that saw it.
  const double margin = kMarginScales * l;
  x0_ = bounds_.min_x - margin;
  y0_ = bounds_.min_y - margin;
  nx_ = std::max(1, static_cast<int>(std::ceil((bounds_.width() + 2 * margin) / tile_m_)));
  ny_ = std::max(1, static_cast<int>(std::ceil((bounds_.height() + 2 * margin) / tile_m_)));
  tiles_.resize(static_cast<size_t>(nx_) * ny_);

  // Bucket readings by tile, then gather each tile's window from its neighbours.
  std::vector<std::vector<const GpObservation*>> bucket(tiles_.size());
  for (const auto& o : in.obs) bucket[static_cast<size_t>(tile_index(o.x, o.y))].push_back(&o);
  const int reach = static_cast<int>(std::ceil(margin / tile_m_));
  std::vector<const GpObservation*> window;
  for (int ty = 0; ty < ny_; ++ty)
    for (int tx = 0; tx < nx_; ++tx) {
      Tile& t = tiles_[static_cast<size_t>(ty) * nx_ + tx];
      t.cx = x0_ + (tx + 0.5) * tile_m_;
      t.cy = y0_ + (ty + 0.5) * tile_m_;
      const double half = tile_m_ / 2 + margin;
      window.clear();
      for (int dy = -reach; dy <= reach; ++dy)
        for (int dx = -reach; dx <= reach; ++dx) {
          const int ux = tx + dx, uy = ty + dy;
          if (ux < 0 || uy < 0 || ux >= nx_ || uy >= ny_) continue;
          for (const GpObservation* o : bucket[static_cast<size_t>(uy) * nx_ + ux])
            if (std::abs(o->x - t.cx) <= half && std::abs(o->y - t.cy) <= half) window.push_back(o);
        }
      if (!window.empty()) fit_tile(t, window);
    }
}

int GpFieldMap::tile_index(double x, double y) const {
  const int tx = static_cast<int>(std::floor((x - x0_) / tile_m_));
  const int ty = static_cast<int>(std::floor((y - y0_) / tile_m_));
  if (tx < 0 || ty < 0 || tx >= nx_ || ty >= ny_) return -1;
  return ty * nx_ + tx;
}

void GpFieldMap::basis(double x, double y, double cx, double cy, double* out) const {
  // phi_(a,b)(x, y) = L^-1 sin(pi a (x - cx + L) / 2L) sin(pi b (y - cy + L) / 2L); the sines of
  // all multiples come from one sin/cos pair per axis by the angle-addition recurrence.
  const double L = half_box_m_;
  const double tx = std::numbers::pi * (x - cx + L) / (2 * L), ty = std::numbers::pi * (y - cy + L) / (2 * L);
  double sx[kMaxPerAxis + 1], sy[kMaxPerAxis + 1];   // the constructor refuses more
  const int n = n_per_axis_;
  const double cx1 = std::cos(tx), sx1 = std::sin(tx), cy1 = std::cos(ty), sy1 = std::sin(ty);
  double c = cx1, s = sx1, c2 = cy1, s2 = sy1;
  for (int a = 1; a <= n; ++a) {
    sx[a] = s;
    sy[a] = s2;
    const double cn = c * cx1 - s * sx1, sn = s * cx1 + c * sx1;
    c = cn;
    s = sn;
    const double cn2 = c2 * cy1 - s2 * sy1, sn2 = s2 * cy1 + c2 * sy1;
    c2 = cn2;
    s2 = sn2;
  }
  const double inv_l = 1.0 / L;
  for (size_t j = 0; j < freq_.size(); ++j) out[j] = inv_l * sx[freq_[j].first] * sy[freq_[j].second];
}

void GpFieldMap::fit_tile(Tile& t, const std::vector<const GpObservation*>& obs) const {
  const Eigen::Index m = static_cast<Eigen::Index>(freq_.size());
  const double nv = hyper_.noise_sd_ut * hyper_.noise_sd_ut;
  // Precision A = Phi' W Phi + diag(1/S), b = Phi' W (y - mean), accumulated in blocks of rows.
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(m, m);
  Eigen::VectorXd b = Eigen::VectorXd::Zero(m);
  constexpr Eigen::Index kBlock = 256;
  Eigen::MatrixXd phi(kBlock, m);
  Eigen::VectorXd r(kBlock);
  std::vector<double> row(static_cast<size_t>(m));
  for (size_t start = 0; start < obs.size(); start += kBlock) {
    const Eigen::Index rows = static_cast<Eigen::Index>(std::min<size_t>(kBlock, obs.size() - start));
    for (Eigen::Index i = 0; i < rows; ++i) {
      const GpObservation& o = *obs[start + static_cast<size_t>(i)];
      basis(o.x, o.y, t.cx, t.cy, row.data());
      const double sw = 1.0 / std::sqrt(nv + o.extra_var);
      for (Eigen::Index j = 0; j < m; ++j) phi(i, j) = row[static_cast<size_t>(j)] * sw;
      r[i] = (o.value - hyper_.mean_ut) * sw;
    }
    a.selfadjointView<Eigen::Lower>().rankUpdate(phi.topRows(rows).transpose());
    b.noalias() += phi.topRows(rows).transpose() * r.head(rows);
  }
  for (Eigen::Index j = 0; j < m; ++j) a(j, j) += 1.0 / prior_var_[j];
  Eigen::LLT<Eigen::MatrixXd> llt(a);
  if (llt.info() != Eigen::Success) return;   // cannot happen with a positive prior; stay prior
  t.w = llt.solve(b);
  t.l = llt.matrixL().toDenseMatrix().cast<float>();
  t.empty = false;
}

GpPrediction GpFieldMap::predict_in(const Tile& t, const double* phi) const {
  const Eigen::Index m = static_cast<Eigen::Index>(freq_.size());
  const Eigen::Map<const Eigen::VectorXd> f(phi, m);
  const double s2 = hyper_.signal_sd_ut * hyper_.signal_sd_ut;
  // Prior variance the basis represents here; the rest (truncation, the box's boundary) is added.
  const double represented = f.cwiseAbs2().dot(prior_var_);
  const double missing = std::max(0.0, s2 - represented);
  GpPrediction p;
  if (t.empty) {
    p.mean_ut = hyper_.mean_ut;
    p.sd_ut = hyper_.signal_sd_ut;
    return p;
  }
  p.mean_ut = hyper_.mean_ut + f.dot(t.w);
  Eigen::VectorXf v = f.cast<float>();
  t.l.triangularView<Eigen::Lower>().solveInPlace(v);
  p.sd_ut = std::sqrt(std::max(0.0, static_cast<double>(v.squaredNorm()) + missing));
  return p;
}

GpPrediction GpFieldMap::predict(double x, double y) const {
  const int ti = tile_index(x, y);
  if (ti < 0) return {hyper_.mean_ut, hyper_.signal_sd_ut};
  const Tile& t = tiles_[static_cast<size_t>(ti)];
  std::vector<double> phi(freq_.size());
  basis(x, y, t.cx, t.cy, phi.data());
  return predict_in(t, phi.data());
}

double GpFieldMap::reading_sd(const GpPrediction& p) const {
  return std::sqrt(p.sd_ut * p.sd_ut + hyper_.reading_noise_var());
}

std::vector<GpPrediction> GpFieldMap::predict_many(const std::vector<Point2>& pts, bool with_sd) const {
  std::vector<GpPrediction> out(pts.size(), GpPrediction{hyper_.mean_ut, hyper_.signal_sd_ut});
  // Group the points by tile so each tile's factor is used for a block of right-hand sides.
  std::vector<std::vector<size_t>> by_tile(tiles_.size());
  for (size_t i = 0; i < pts.size(); ++i) {
    const int ti = tile_index(pts[i].x, pts[i].y);
    if (ti >= 0) by_tile[static_cast<size_t>(ti)].push_back(i);
  }
  const Eigen::Index m = static_cast<Eigen::Index>(freq_.size());
  const double s2 = hyper_.signal_sd_ut * hyper_.signal_sd_ut;
  Eigen::MatrixXd phi;
  Eigen::MatrixXf v;
  for (size_t ti = 0; ti < tiles_.size(); ++ti) {
    const auto& idx = by_tile[ti];
    if (idx.empty()) continue;
    const Tile& t = tiles_[ti];
    if (t.empty) continue;   // prior, already filled in
    phi.resize(m, static_cast<Eigen::Index>(idx.size()));
    for (size_t k = 0; k < idx.size(); ++k) basis(pts[idx[k]].x, pts[idx[k]].y, t.cx, t.cy, phi.col(static_cast<Eigen::Index>(k)).data());
    const Eigen::VectorXd mean = phi.transpose() * t.w;
    if (with_sd) {
      v = phi.cast<float>();
      t.l.triangularView<Eigen::Lower>().solveInPlace(v);
    }
    for (size_t k = 0; k < idx.size(); ++k) {
      const Eigen::Index kk = static_cast<Eigen::Index>(k);
      GpPrediction& p = out[idx[k]];
      p.mean_ut = hyper_.mean_ut + mean[kk];
      if (with_sd) {
        const double missing = std::max(0.0, s2 - phi.col(kk).cwiseAbs2().dot(prior_var_));
        p.sd_ut = std::sqrt(std::max(0.0, static_cast<double>(v.col(kk).squaredNorm()) + missing));
      } else {
        p.sd_ut = 0.0;
      }
    }
  }
  return out;
}

}  // namespace lodestone
