// Algorithm 1 in the log domain. The scan is written as one pass per component over contiguous
// columns so the compiler vectorises it; exp() is only taken for weights that can matter.
#include "fingerprint/measurement_model.h"

#include <Eigen/Core>

#include "fingerprint/fast_exp.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace lodestone {


MeasurementModel::MeasurementModel(const FingerprintDb& db, MeasurementModelParams params)
    : db_(db), params_(params), comps_(components_for(params.components, db.has_tilt())) {
  if (!(params_.sigma_ut > 0.0) || !std::isfinite(params_.sigma_ut))
    throw std::invalid_argument("sigma must be a positive number of microtesla");
}

void MeasurementModel::log_likelihood(const ComponentValues& z, std::vector<double>& out) const {
  const Eigen::Index n = static_cast<Eigen::Index>(db_.size());
  out.resize(db_.size());
  Eigen::Map<Eigen::ArrayXd> l(out.data(), n);
  l.setZero();
  const double inv_two_var = 1.0 / (2.0 * params_.sigma_ut * params_.sigma_ut);
  for (Component c : comps_) {
    const double zc = value(z, c);
    if (!std::isfinite(zc))
      throw std::invalid_argument("the reading has no finite " + std::string(component_name(c)) +
                                  " component");
    const Eigen::Map<const Eigen::ArrayXd> col(db_.column(c).data(), n);
    l -= (col - zc).square() * inv_two_var;
  }
}

#pragma GCC diagnostic ignored "-Wpsabi"  // the kernels pass no vectors across a call boundary

namespace {

// The hot path (one localization against 10^4 fingerprints in well under 30 us) runs on four-lane
// vectors in three passes: the log-likelihood with the components fused, its maximum, then exp with
// the normaliser and the position moments fused. On x86-64 each kernel is also compiled for AVX2 and
// picked at load time; lanes and the scalar tail are combined in a fixed order and nothing is
// contracted into FMA (ISO C++ mode), so every machine gives bit-identical results.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && !defined(__SANITIZE_ADDRESS__)
#define LODESTONE_KERNEL [[gnu::target_clones("avx2", "default")]]
#else
#define LODESTONE_KERNEL
#endif

constexpr double kCutoff = -40.0;  // e^-40 = 4e-18: cannot change a double sum of up to 10^6 terms

template <typename V>
[[gnu::always_inline]] inline V load(const double* p) {
  V v;
  __builtin_memcpy(&v, p, sizeof v);
  return v;
}

struct Sums {
  double w = 0, x = 0, y = 0, xx = 0, yy = 0, xy = 0;
};

LODESTONE_KERNEL void log_likelihood_kernel(const double* c0, const double* c1, const double* c2, double z0, double z1,
                                            double z2, double s0, double s1, double s2, double* w, size_t n) {
  const size_t n4 = n & ~size_t{3};
  for (size_t i = 0; i < n4; i += 4) {
    const Double4 a = load<Double4>(c0 + i) - z0, b = load<Double4>(c1 + i) - z1, c = load<Double4>(c2 + i) - z2;
    const Double4 l = -(a * a * s0 + b * b * s1 + c * c * s2);
    __builtin_memcpy(w + i, &l, sizeof l);
  }
  for (size_t i = n4; i < n; ++i) {
    const double a = c0[i] - z0, b = c1[i] - z1, c = c2[i] - z2;
    w[i] = -(a * a * s0 + b * b * s1 + c * c * s2);
  }
}

LODESTONE_KERNEL double max_kernel(const double* w, size_t n) {
  const double neg_inf = -std::numeric_limits<double>::infinity();
  const size_t n4 = n & ~size_t{3};
  Double4 m = {neg_inf, neg_inf, neg_inf, neg_inf};
  for (size_t i = 0; i < n4; i += 4) {
    const Double4 l = load<Double4>(w + i);
    m = l > m ? l : m;  // NaN never wins
  }
  double best = neg_inf;
  for (int k = 0; k < 4; ++k) best = m[k] > best ? m[k] : best;
  for (size_t i = n4; i < n; ++i) best = w[i] > best ? w[i] : best;
  return best;
}

LODESTONE_KERNEL Sums weight_kernel(double* w, const double* xs, const double* ys, double x0, double y0, double best,
                                    size_t n) {
  const size_t n4 = n & ~size_t{3};
  const Double4 zero = {0, 0, 0, 0};
  const Double4 floor4 = zero + kCutoff;
  Double4 s0 = zero, sx = zero, sy = zero, sxx = zero, syy = zero, sxy = zero;
  for (size_t i = 0; i < n4; i += 4) {
    const Double4 d = load<Double4>(w + i) - best;
    const auto valid = d > floor4;  // false for NaN and -inf
    const Double4 e = exp_nonpositive(valid ? d : floor4);
    const Double4 wt = valid ? e : zero;
    __builtin_memcpy(w + i, &wt, sizeof wt);
    const Double4 x = load<Double4>(xs + i) - x0, y = load<Double4>(ys + i) - y0;
    s0 += wt;
    sx += wt * x;
    sy += wt * y;
    sxx += wt * x * x;
    syy += wt * y * y;
    sxy += wt * x * y;
  }
  Sums t;
  for (int k = 0; k < 4; ++k) {
    t.w += s0[k];
    t.x += sx[k];
    t.y += sy[k];
    t.xx += sxx[k];
    t.yy += syy[k];
    t.xy += sxy[k];
  }
  for (size_t i = n4; i < n; ++i) {
    const double d = w[i] - best;
    const double wt = d > kCutoff ? exp_nonpositive(d) : 0.0;
    w[i] = wt;
    const double x = xs[i] - x0, y = ys[i] - y0;
    t.w += wt;
    t.x += wt * x;
    t.y += wt * y;
    t.xx += wt * x * x;
    t.yy += wt * y * y;
    t.xy += wt * x * y;
  }
  return t;
}

}  // namespace

PosteriorMoments MeasurementModel::posterior(const ComponentValues& z, std::vector<double>& weights,
                                             const std::vector<char>* mask, std::optional<size_t> exclude) const {
  if (db_.empty()) throw std::invalid_argument("the fingerprint database is empty");
  const size_t n = db_.size();
  weights.resize(n);
  double* w = weights.data();
  const double neg_inf = -std::numeric_limits<double>::infinity();
  const double inv_two_var = 1.0 / (2.0 * params_.sigma_ut * params_.sigma_ut);

  // l_i = -sum_c (z_c - m_ic)^2 / (2 sigma^2) over up to three components (unused slots weigh 0).
  std::array<const double*, 3> col{};
  std::array<double, 3> zc{}, scale{};
  for (size_t k = 0; k < 3; ++k) {
    if (k < comps_.size()) {
      zc[k] = value(z, comps_[k]);
      if (!std::isfinite(zc[k]))
        throw std::invalid_argument("the reading has no finite " + std::string(component_name(comps_[k])) +
                                    " component");
      col[k] = db_.column(comps_[k]).data();
      scale[k] = inv_two_var;
    } else {
      col[k] = col[0];
      zc[k] = zc[0];
    }
  }
  log_likelihood_kernel(col[0], col[1], col[2], zc[0], zc[1], zc[2], scale[0], scale[1], scale[2], w, n);
  // Masked fingerprints and the excluded one get -inf; one with a missing (NaN) component loses
  // every comparison, so it is never the best, and gets weight 0.
  if (mask)
    for (size_t i = 0; i < n; ++i)
      if (!(*mask)[i]) w[i] = neg_inf;
  if (exclude && *exclude < n) w[*exclude] = neg_inf;

  const double best = max_kernel(w, n);
  if (!(best > neg_inf)) throw std::invalid_argument("no candidate fingerprint for this reading");
  size_t best_i = 0;
  while (!(w[best_i] == best)) ++best_i;

  const double x0 = db_.x(best_i), y0 = db_.y(best_i);
  const Sums t = weight_kernel(w, db_.xs().data(), db_.ys().data(), x0, y0, best, n);
  const double inv = 1.0 / t.w;  // t.w >= 1: the best term is exp(0)
  Eigen::Map<Eigen::ArrayXd>(w, static_cast<Eigen::Index>(n)) *= inv;
  PosteriorMoments m;
  m.best = best_i;
  m.mean_dx = t.x * inv;
  m.mean_dy = t.y * inv;
  m.e_dxdx = t.xx * inv;
  m.e_dydy = t.yy * inv;
  m.e_dxdy = t.xy * inv;
  return m;
}

}  // namespace lodestone
