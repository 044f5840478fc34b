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

// The hot path (one localization against 10^4 fingerprints in about 30 us) runs on vectors in three
// passes: the log-likelihood with the components fused, its maximum, then exp with the normaliser
// and the position moments fused. Each pass is a template over the lane type, instantiated for
// SSE2 (two lanes, every x86-64) and, in optimised x86-64 GCC builds, for AVX2 (four lanes) chosen
// at run time. Nothing is contracted into FMA (ISO C++ mode) and lanes are combined in a fixed order,
// so a machine always gives the same result; SSE2 and AVX2 machines differ only by rounding in the
// sums' order (about 1e-15 relative).
// (The AVX2 variant is left out of unoptimised builds: GCC 12 at -O0 miscompiled it.)
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && defined(__OPTIMIZE__) && \
    !defined(__SANITIZE_ADDRESS__)
#define LODESTONE_AVX2_KERNELS 1
#else
#define LODESTONE_AVX2_KERNELS 0
#endif

constexpr double kCutoff = -40.0;  // e^-40 = 4e-18: cannot change a double sum of up to 10^6 terms

template <typename V>
constexpr size_t lanes = sizeof(V) / sizeof(double);

template <typename V>
[[gnu::always_inline]] inline V load(const double* p) {
  V v;
  __builtin_memcpy(&v, p, sizeof v);
  return v;
}

template <typename V>
[[gnu::always_inline]] inline V splat(double x) {
  V v;
  for (size_t k = 0; k < lanes<V>; ++k) v[k] = x;
  return v;
}

struct Sums {
  double w = 0, x = 0, y = 0, xx = 0, yy = 0, xy = 0;
};

struct KernelArgs {
  const double* col[3];
  double z[3];
  double scale[3];
  const double* xs;
  const double* ys;
};

// Each pass copies its arguments by value: writes through w could otherwise alias them, forcing a
// reload in every iteration.
template <typename V>
[[gnu::always_inline]] inline void log_likelihood_pass(const KernelArgs a, double* w, size_t n) {
  constexpr size_t L = lanes<V>;
  const size_t nv = n - n % L;
  for (size_t i = 0; i < nv; i += L) {
    const V d0 = load<V>(a.col[0] + i) - a.z[0], d1 = load<V>(a.col[1] + i) - a.z[1],
            d2 = load<V>(a.col[2] + i) - a.z[2];
    const V l = -(d0 * d0 * a.scale[0] + d1 * d1 * a.scale[1] + d2 * d2 * a.scale[2]);
    __builtin_memcpy(w + i, &l, sizeof l);
  }
  for (size_t i = nv; i < n; ++i) {
    const double d0 = a.col[0][i] - a.z[0], d1 = a.col[1][i] - a.z[1], d2 = a.col[2][i] - a.z[2];
    w[i] = -(d0 * d0 * a.scale[0] + d1 * d1 * a.scale[1] + d2 * d2 * a.scale[2]);
  }
}

template <typename V>
[[gnu::always_inline]] inline double max_pass(const double* w, size_t n) {
  constexpr size_t L = lanes<V>;
  const double neg_inf = -std::numeric_limits<double>::infinity();
  const size_t nv = n - n % L;
  V m = splat<V>(neg_inf);
  for (size_t i = 0; i < nv; i += L) {
    const V l = load<V>(w + i);
    m = l > m ? l : m;  // NaN never wins
  }
  double best = neg_inf;
  for (size_t k = 0; k < L; ++k) best = m[k] > best ? m[k] : best;
  for (size_t i = nv; i < n; ++i) best = w[i] > best ? w[i] : best;
  return best;
}

template <typename V>
[[gnu::always_inline]] inline Sums weight_pass(const KernelArgs a, double* w, double x0, double y0, double best,
                                               size_t n) {
  constexpr size_t L = lanes<V>;
  const size_t nv = n - n % L;
  const V zero = splat<V>(0.0), floor = splat<V>(kCutoff);
  V s0 = zero, sx = zero, sy = zero, sxx = zero, syy = zero, sxy = zero;
  for (size_t i = 0; i < nv; i += L) {
    const V d = load<V>(w + i) - best;
    const auto valid = d > floor;  // false for NaN and -inf
    const V e = exp_nonpositive(valid ? d : floor);
    const V wt = valid ? e : zero;
    __builtin_memcpy(w + i, &wt, sizeof wt);
    const V x = load<V>(a.xs + i) - x0, y = load<V>(a.ys + i) - y0;
    s0 += wt;
    sx += wt * x;
    sy += wt * y;
    sxx += wt * x * x;
    syy += wt * y * y;
    sxy += wt * x * y;
  }
  Sums t;
  for (size_t k = 0; k < L; ++k) {
    t.w += s0[k];
    t.x += sx[k];
    t.y += sy[k];
    t.xx += sxx[k];
    t.yy += syy[k];
    t.xy += sxy[k];
  }
  for (size_t i = nv; i < n; ++i) {
    const double d = w[i] - best;
    const double wt = d > kCutoff ? exp_nonpositive(d) : 0.0;
    w[i] = wt;
    const double x = a.xs[i] - x0, y = a.ys[i] - y0;
    t.w += wt;
    t.x += wt * x;
    t.y += wt * y;
    t.xx += wt * x * x;
    t.yy += wt * y * y;
    t.xy += wt * x * y;
  }
  return t;
}

void log_likelihood_sse2(const KernelArgs& a, double* w, size_t n) { log_likelihood_pass<Double2>(a, w, n); }
double max_sse2(const double* w, size_t n) { return max_pass<Double2>(w, n); }
Sums weight_sse2(const KernelArgs& a, double* w, double x0, double y0, double best, size_t n) {
  return weight_pass<Double2>(a, w, x0, y0, best, n);
}
#if LODESTONE_AVX2_KERNELS
[[gnu::target("avx2")]] void log_likelihood_avx2(const KernelArgs& a, double* w, size_t n) {
  log_likelihood_pass<Double4>(a, w, n);
}
[[gnu::target("avx2")]] double max_avx2(const double* w, size_t n) { return max_pass<Double4>(w, n); }
[[gnu::target("avx2")]] Sums weight_avx2(const KernelArgs& a, double* w, double x0, double y0, double best, size_t n) {
  return weight_pass<Double4>(a, w, x0, y0, best, n);
}
bool use_avx2() {
  static const bool yes = __builtin_cpu_supports("avx2");
  return yes;
}
#else
constexpr bool use_avx2() { return false; }
#endif

void log_likelihood_kernel(const KernelArgs& a, double* w, size_t n) {
#if LODESTONE_AVX2_KERNELS
  if (use_avx2()) return log_likelihood_avx2(a, w, n);
#endif
  log_likelihood_sse2(a, w, n);
}
double max_kernel(const double* w, size_t n) {
#if LODESTONE_AVX2_KERNELS
  if (use_avx2()) return max_avx2(w, n);
#endif
  return max_sse2(w, n);
}
Sums weight_kernel(const KernelArgs& a, double* w, double x0, double y0, double best, size_t n) {
#if LODESTONE_AVX2_KERNELS
  if (use_avx2()) return weight_avx2(a, w, x0, y0, best, n);
#endif
  return weight_sse2(a, w, x0, y0, best, n);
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
  KernelArgs args{};
  for (size_t k = 0; k < 3; ++k) {
    if (k < comps_.size()) {
      args.z[k] = value(z, comps_[k]);
      if (!std::isfinite(args.z[k]))
        throw std::invalid_argument("the reading has no finite " + std::string(component_name(comps_[k])) +
                                    " component");
      args.col[k] = db_.column(comps_[k]).data();
      args.scale[k] = inv_two_var;
    } else {
      args.col[k] = args.col[0];
      args.z[k] = args.z[0];
      args.scale[k] = 0.0;
    }
  }
  args.xs = db_.xs().data();
  args.ys = db_.ys().data();
  log_likelihood_kernel(args, w, n);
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
  const Sums t = weight_kernel(args, w, x0, y0, best, n);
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
