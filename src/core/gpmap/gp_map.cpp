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
// The residual GP is modelled when the cutoff leaves out more than this share of the prior variance
// (the Matern 3/2; the squared exponential's 0.2 % is only added back).
constexpr double kResidualShare = 0.01;
constexpr int kResidualNeighbours = 8;  // nearest readings it is predicted from
constexpr double kResidualReach = 3.0;   // in its length-scales: correlation 3.4 % there

// The residual's correlation, a Matern 3/2, and its slope over r, in units of its length-scale,
// tabulated against the squared distance (a kriging needs a few dozen of them per point).
struct ResidualTable {
  static constexpr int N = 4096;
  double corr[N + 2], slope[N + 2];
  ResidualTable() {
    const double reach2 = kResidualReach * kResidualReach;
    for (int i = 0; i <= N + 1; ++i) {
      const double a = std::sqrt(3.0 * reach2 * i / N);
      corr[i] = (1.0 + a) * std::exp(-a);
      slope[i] = -3.0 * std::exp(-a);
    }
  }
};
const ResidualTable& residual_table() {
  static const ResidualTable t;
  return t;
}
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

  // The residual GP: its spectrum flat up to the cutoff (length-scale sqrt(3) / cutoff, 0.35 l for
  // the Matern), its variance what the basis leaves out at each point, its data each reading's
  // residual from the basis mean of its own tile.
  if (gp_truncated_share(h) <= kResidualShare) return;
  resid_l_ = std::sqrt(3.0) / wmax;
  rcell_ = kResidualReach * resid_l_ / 4;   // the nearest few are found in the first rings
  rx0_ = bounds_.min_x;
  ry0_ = bounds_.min_y;
  auto cells = [&] {
    rnx_ = std::max(1, static_cast<int>(std::ceil(bounds_.width() / rcell_ + 1e-9)));
    rny_ = std::max(1, static_cast<int>(std::ceil(bounds_.height() / rcell_ + 1e-9)));
  };
  cells();
  const double max_cells = 4.0 * static_cast<double>(in.obs.size()) + 1e6;
  if (static_cast<double>(rnx_) * rny_ > max_cells) {
    // A huge floor against few readings: coarser cells (each holds more; the reach stays).
    rcell_ *= std::sqrt(static_cast<double>(rnx_) * rny_ / max_cells);
    cells();
  }
  readings_.reserve(in.obs.size());
  std::vector<double> phi(freq_.size());
  std::vector<unsigned> cell_of;
  cell_of.reserve(in.obs.size());
  rstart_.assign(static_cast<size_t>(rnx_) * rny_ + 1, 0);
  for (const auto& o : in.obs) {
    const Tile& t = tiles_[static_cast<size_t>(tile_index(o.x, o.y))];
    basis(o.x, o.y, t.cx, t.cy, phi.data());
    double mean_b = h.mean_ut;
    if (!t.empty)
      mean_b += Eigen::Map<const Eigen::VectorXd>(phi.data(), static_cast<Eigen::Index>(phi.size())).dot(t.w);
    readings_.push_back(
        {o.x, o.y, o.value - mean_b, h.noise_sd_ut * h.noise_sd_ut + o.extra_var, missing_var(phi.data())});
    const int gx = std::clamp(static_cast<int>((o.x - rx0_) / rcell_), 0, rnx_ - 1);
    const int gy = std::clamp(static_cast<int>((o.y - ry0_) / rcell_), 0, rny_ - 1);
    cell_of.push_back(static_cast<unsigned>(gy * rnx_ + gx));
    ++rstart_[cell_of.back() + 1];
  }
  for (size_t c = 1; c < rstart_.size(); ++c) rstart_[c] += rstart_[c - 1];
  ritems_.resize(readings_.size());
  std::vector<unsigned> fill(rstart_.begin(), rstart_.end() - 1);
  for (size_t i = 0; i < readings_.size(); ++i) ritems_[fill[cell_of[i]]++] = static_cast<unsigned>(i);
}

double GpFieldMap::missing_var(const double* phi) const {
  const double s2 = hyper_.signal_sd_ut * hyper_.signal_sd_ut;
  double represented = 0.0;
  for (size_t j = 0; j < freq_.size(); ++j) represented += phi[j] * phi[j] * prior_var_[static_cast<Eigen::Index>(j)];
  return std::max(0.0, s2 - represented);
}

GpFieldMap::Residual GpFieldMap::residual(double x, double y, double missing) const {
  Residual out;
  out.var = missing;
  if (resid_l_ <= 0 || !(missing > 0)) return out;
  // The nearest readings within reach, kept sorted by distance.
  constexpr int K = kResidualNeighbours;
  const double reach = kResidualReach * resid_l_;
  double nd2[K];
  unsigned ni[K];
  int n = 0;
  // Rings of cells outward from the point's, until no unseen cell can hold a nearer reading.
  const int cx = static_cast<int>(std::floor((x - rx0_) / rcell_));
  const int cy = static_cast<int>(std::floor((y - ry0_) / rcell_));
  auto scan = [&](int gx, int gy) {
    if (gx < 0 || gy < 0 || gx >= rnx_ || gy >= rny_) return;
    const size_t c = static_cast<size_t>(gy) * static_cast<size_t>(rnx_) + static_cast<size_t>(gx);
    for (unsigned k = rstart_[c]; k < rstart_[c + 1]; ++k) {
      const Reading& r = readings_[ritems_[k]];
      const double d2 = (r.x - x) * (r.x - x) + (r.y - y) * (r.y - y);
      if (d2 >= reach * reach || (n == K && d2 >= nd2[K - 1])) continue;
      int pos = n < K ? n++ : K - 1;
      while (pos > 0 && nd2[pos - 1] > d2) {
        nd2[pos] = nd2[pos - 1];
        ni[pos] = ni[pos - 1];
        --pos;
      }
      nd2[pos] = d2;
      ni[pos] = ritems_[k];
    }
  };
  const int rings = static_cast<int>(std::ceil(reach / rcell_)) + 1;
  for (int ring = 0; ring <= rings; ++ring) {
    const double near = (ring - 1) * rcell_;   // no reading of this ring is nearer
    if (ring > 0 && (near >= reach || (n == K && near * near >= nd2[K - 1]))) break;
    if (ring == 0) {
      scan(cx, cy);
      continue;
    }
    for (int d = -ring; d <= ring; ++d) {
      scan(cx + d, cy - ring);
      scan(cx + d, cy + ring);
    }
    for (int d = -ring + 1; d <= ring - 1; ++d) {
      scan(cx - ring, cy + d);
      scan(cx + ring, cy + d);
    }
  }
  if (n == 0) return out;
  // Kriging of the residuals: C the covariance of the readings' residuals (with their noise), c
  // their covariance with the point; mean c' C^-1 e, variance missing - c' C^-1 c.
  double cm[K * K], c[K], e[K], sq[K];
  const double sm = std::sqrt(missing);
  const ResidualTable& tab = residual_table();
  const double to_index = ResidualTable::N / (reach * reach);
  auto lookup = [&](const double* table, double d2) {   // linear in the squared distance
    const double u = std::min(d2 * to_index, static_cast<double>(ResidualTable::N));
    const int i = static_cast<int>(u);
    return table[i] + (u - i) * (table[i + 1] - table[i]);
  };
  for (int a = 0; a < n; ++a) {
    const Reading& ra = readings_[ni[a]];
    sq[a] = std::sqrt(ra.missing);
    c[a] = sm * sq[a] * lookup(tab.corr, nd2[a]);
    e[a] = ra.resid;
    for (int b = 0; b < a; ++b) {
      const Reading& rb = readings_[ni[b]];
      const double dx = ra.x - rb.x, dy = ra.y - rb.y;
      cm[a * K + b] = sq[a] * sq[b] * lookup(tab.corr, dx * dx + dy * dy);
    }
    cm[a * K + a] = ra.missing + ra.noise_var + 1e-9 * missing;
  }
  // Cholesky in place (lower triangle), then forward solves for c and e.
  for (int j = 0; j < n; ++j) {
    double d = cm[j * K + j];
    for (int k = 0; k < j; ++k) d -= cm[j * K + k] * cm[j * K + k];
    if (!(d > 0)) return out;   // not with positive noise; stay the residual's prior
    d = std::sqrt(d);
    cm[j * K + j] = d;
    for (int i = j + 1; i < n; ++i) {
      double v = cm[i * K + j];
      for (int k = 0; k < j; ++k) v -= cm[i * K + k] * cm[j * K + k];
      cm[i * K + j] = v / d;
    }
  }
  double vc[K], ve[K];
  double explained = 0.0;
  for (int i = 0; i < n; ++i) {
    double a = c[i], b = e[i];
    for (int k = 0; k < i; ++k) {
      a -= cm[i * K + k] * vc[k];
      b -= cm[i * K + k] * ve[k];
    }
    vc[i] = a / cm[i * K + i];
    ve[i] = b / cm[i * K + i];
    explained += vc[i] * vc[i];
    out.mean += vc[i] * ve[i];
  }
  out.var = std::max(0.0, missing - explained);
  // beta = C^-1 e (the backward solve) for the gradient of the mean; the left-out variance is taken
  // as constant over the reach.
  double beta[K];
  for (int i = n - 1; i >= 0; --i) {
    double b = ve[i];
    for (int k = i + 1; k < n; ++k) b -= cm[k * K + i] * beta[k];
    beta[i] = b / cm[i * K + i];
  }
  for (int a = 0; a < n; ++a) {
    const Reading& ra = readings_[ni[a]];
    const double w = beta[a] * sm * sq[a] * lookup(tab.slope, nd2[a]) / (resid_l_ * resid_l_);
    out.grad_x += w * (x - ra.x);
    out.grad_y += w * (y - ra.y);
  }
  return out;
}

int GpFieldMap::tile_index(double x, double y) const {
  const int tx = static_cast<int>(std::floor((x - x0_) / tile_m_));
  const int ty = static_cast<int>(std::floor((y - y0_) / tile_m_));
  if (tx < 0 || ty < 0 || tx >= nx_ || ty >= ny_) return -1;
  return ty * nx_ + tx;
}

void GpFieldMap::basis(double x, double y, double cx, double cy, double* out, double* dx, double* dy) const {
  // phi_(a,b)(x, y) = L^-1 sin(pi a (x - cx + L) / 2L) sin(pi b (y - cy + L) / 2L); the sines of
  // all multiples come from one sin/cos pair per axis by the angle-addition recurrence.
  const double L = half_box_m_;
  const double tx = std::numbers::pi * (x - cx + L) / (2 * L), ty = std::numbers::pi * (y - cy + L) / (2 * L);
  double sx[kMaxPerAxis + 1], sy[kMaxPerAxis + 1];   // the constructor refuses more
  double cxa[kMaxPerAxis + 1], cya[kMaxPerAxis + 1];
  const int n = n_per_axis_;
  const double cx1 = std::cos(tx), sx1 = std::sin(tx), cy1 = std::cos(ty), sy1 = std::sin(ty);
  double c = cx1, s = sx1, c2 = cy1, s2 = sy1;
  for (int a = 1; a <= n; ++a) {
    sx[a] = s;
    sy[a] = s2;
    cxa[a] = c;
    cya[a] = c2;
    const double cn = c * cx1 - s * sx1, sn = s * cx1 + c * sx1;
    c = cn;
    s = sn;
    const double cn2 = c2 * cy1 - s2 * sy1, sn2 = s2 * cy1 + c2 * sy1;
    c2 = cn2;
    s2 = sn2;
  }
  const double inv_l = 1.0 / L;
  for (size_t j = 0; j < freq_.size(); ++j) out[j] = inv_l * sx[freq_[j].first] * sy[freq_[j].second];
  if (!dx || !dy) return;
  // d/dx sin(pi a (x - cx + L) / 2L) = (pi a / 2L) cos(pi a (x - cx + L) / 2L)
  const double k = std::numbers::pi / (2 * L) * inv_l;
  for (size_t j = 0; j < freq_.size(); ++j) {
    const int a = freq_[j].first, b = freq_[j].second;
    dx[j] = k * a * cxa[a] * sy[b];
    dy[j] = k * b * sx[a] * cya[b];
  }
}

void GpFieldMap::fit_tile(Tile& t, const std::vector<const GpObservation*>& obs) const {
  const Eigen::Index m = static_cast<Eigen::Index>(freq_.size());
  const bool residual_gp = gp_truncated_share(hyper_) > kResidualShare;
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
      // With the residual GP, the left-out field is noise to the basis: its marginal variance at this
      // reading (the basis would otherwise bend to fit it, and the residual GP fit it again).
      const double sw = 1.0 / std::sqrt(nv + o.extra_var + (residual_gp ? missing_var(row.data()) : 0.0));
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

GpPrediction GpFieldMap::predict(double x, double y) const {
  const int ti = tile_index(x, y);
  if (ti < 0) return {hyper_.mean_ut, hyper_.signal_sd_ut};
  const Tile& t = tiles_[static_cast<size_t>(ti)];
  if (t.empty) return {hyper_.mean_ut, hyper_.signal_sd_ut};
  const Eigen::Index m = static_cast<Eigen::Index>(freq_.size());
  Eigen::VectorXd phi(m), dx(m), dy(m);
  basis(x, y, t.cx, t.cy, phi.data(), dx.data(), dy.data());
  const Residual r = residual(x, y, missing_var(phi.data()));
  GpPrediction p;
  p.mean_ut = hyper_.mean_ut + phi.dot(t.w) + r.mean;
  p.grad_x = dx.dot(t.w) + r.grad_x;
  p.grad_y = dy.dot(t.w) + r.grad_y;
  Eigen::VectorXf v = phi.cast<float>();
  t.l.triangularView<Eigen::Lower>().solveInPlace(v);
  p.sd_ut = std::sqrt(std::max(0.0, static_cast<double>(v.squaredNorm()) + r.var));
  return p;
}

double GpFieldMap::reading_sd(const GpPrediction& p) const { return std::sqrt(gp_reading_var(hyper_, p)); }

std::vector<GpPrediction> GpFieldMap::predict_many(const std::vector<Point2>& pts, bool with_sd) const {
  std::vector<GpPrediction> out(pts.size(), GpPrediction{hyper_.mean_ut, hyper_.signal_sd_ut});
  // Group the points by tile so each tile's factor is used for a block of right-hand sides.
  std::vector<std::vector<size_t>> by_tile(tiles_.size());
  for (size_t i = 0; i < pts.size(); ++i) {
    const int ti = tile_index(pts[i].x, pts[i].y);
    if (ti >= 0) by_tile[static_cast<size_t>(ti)].push_back(i);
  }
  const Eigen::Index m = static_cast<Eigen::Index>(freq_.size());
  Eigen::MatrixXd phi, dx, dy;
  Eigen::MatrixXf v;
  for (size_t ti = 0; ti < tiles_.size(); ++ti) {
    const auto& idx = by_tile[ti];
    if (idx.empty()) continue;
    const Tile& t = tiles_[ti];
    if (t.empty) continue;   // prior, already filled in
    const Eigen::Index cols = static_cast<Eigen::Index>(idx.size());
    phi.resize(m, cols);
    if (with_sd) {
      dx.resize(m, cols);
      dy.resize(m, cols);
    }
    for (Eigen::Index k = 0; k < cols; ++k) {
      const Point2& q = pts[idx[static_cast<size_t>(k)]];
      basis(q.x, q.y, t.cx, t.cy, phi.col(k).data(), with_sd ? dx.col(k).data() : nullptr,
            with_sd ? dy.col(k).data() : nullptr);
    }
    const Eigen::VectorXd mean = phi.transpose() * t.w;
    Eigen::VectorXd gx, gy;
    if (with_sd) {
      gx = dx.transpose() * t.w;
      gy = dy.transpose() * t.w;
      v = phi.cast<float>();
      t.l.triangularView<Eigen::Lower>().solveInPlace(v);
    }
    for (Eigen::Index k = 0; k < cols; ++k) {
      const Point2& q = pts[idx[static_cast<size_t>(k)]];
      GpPrediction& p = out[idx[static_cast<size_t>(k)]];
      const Residual r = residual(q.x, q.y, missing_var(phi.col(k).data()));
      p.mean_ut = hyper_.mean_ut + mean[k] + r.mean;
      if (with_sd) {
        p.sd_ut = std::sqrt(std::max(0.0, static_cast<double>(v.col(k).squaredNorm()) + r.var));
        p.grad_x = gx[k] + r.grad_x;
        p.grad_y = gy[k] + r.grad_y;
      } else {
        p.sd_ut = 0.0;
      }
    }
  }
  return out;
}

}  // namespace lodestone
