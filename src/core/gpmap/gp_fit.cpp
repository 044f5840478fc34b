#include "gpmap/gp_fit.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <numeric>

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include "gpmap/gp_exact.h"
#include "gpmap/gp_map.h"
#include "gpmap/nelder_mead.h"

namespace lodestone {

namespace {

using Obs = std::vector<GpObservation>;

// Spatially compact blocks: split the readings at the median of the longer axis until a block
// holds at most `max_points`.
void split_blocks(Obs pts, size_t max_points, std::vector<Obs>& out) {
  if (pts.size() <= max_points) {
    out.push_back(std::move(pts));
    return;
  }
  double min_x = 1e300, max_x = -1e300, min_y = 1e300, max_y = -1e300;
  for (const auto& o : pts) {
    min_x = std::min(min_x, o.x), max_x = std::max(max_x, o.x);
    min_y = std::min(min_y, o.y), max_y = std::max(max_y, o.y);
  }
  const bool by_x = max_x - min_x >= max_y - min_y;
  const auto mid = pts.begin() + static_cast<std::ptrdiff_t>(pts.size() / 2);
  std::nth_element(pts.begin(), mid, pts.end(),
                   [by_x](const GpObservation& a, const GpObservation& b) { return by_x ? a.x < b.x : a.y < b.y; });
  Obs right(mid, pts.end());
  pts.erase(mid, pts.end());
  split_blocks(std::move(pts), max_points, out);
  split_blocks(std::move(right), max_points, out);
}

std::vector<Obs> likelihood_blocks(const Obs& all, const GpFitOptions& opt) {
  std::vector<Obs> leaves;
  split_blocks(all, static_cast<size_t>(opt.block_points), leaves);
  if (static_cast<int>(leaves.size()) <= opt.max_blocks) return leaves;
  // The fullest leaves carry the most information about short-range structure and noise.
  std::stable_sort(leaves.begin(), leaves.end(), [](const Obs& a, const Obs& b) { return a.size() > b.size(); });
  std::vector<Obs> chosen;
  const size_t stride = leaves.size() / static_cast<size_t>(opt.max_blocks);
  for (int i = 0; i < opt.max_blocks; ++i) chosen.push_back(leaves[static_cast<size_t>(i) * stride]);
  return chosen;
}

double block_log_likelihood(const std::vector<Obs>& blocks, const GpHyper& h) {
  double sum = 0.0;
  for (const auto& b : blocks) {
    const double ll = gp_log_marginal_likelihood(b, h);
    if (!std::isfinite(ll)) return -std::numeric_limits<double>::infinity();
    sum += ll;
  }
  return sum;
}

// The fold of each reading: its walk when there are several walks (up to `folds`, walks merged
// round-robin), else its time segment within the one walk.
std::vector<int> assign_folds(const Obs& obs, int groups, int folds) {
  std::vector<int> fold(obs.size(), 0);
  if (groups >= 2) {
    for (size_t i = 0; i < obs.size(); ++i) fold[i] = obs[i].group % folds;
    return fold;
  }
  std::vector<size_t> order(obs.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return obs[a].t < obs[b].t; });
  for (size_t k = 0; k < order.size(); ++k)
    fold[order[k]] = std::min(folds - 1, static_cast<int>(k * static_cast<size_t>(folds) / order.size()));
  return fold;
}

double sq_dist(const GpObservation& a, const GpObservation& b) {
  return (a.x - b.x) * (a.x - b.x) + (a.y - b.y) * (a.y - b.y);
}

// Median distance from a reading to its nearest other reading (on at most 1000 of them).
double typical_spacing(const Obs& obs) {
  const size_t n = obs.size(), stride = std::max<size_t>(1, n / 1000);
  std::vector<double> d;
  for (size_t i = 0; i < n; i += stride) {
    double best = 1e300;
    for (size_t j = 0; j < n; ++j)
      if (j != i) {
        const double s = sq_dist(obs[i], obs[j]);
        if (s > 0) best = std::min(best, s);
      }
    if (best < 1e300) d.push_back(std::sqrt(best));
  }
  if (d.empty()) return 0.0;
  std::nth_element(d.begin(), d.begin() + static_cast<std::ptrdiff_t>(d.size() / 2), d.end());
  return d[d.size() / 2];
}

struct CvPoint {
  GpObservation held;
  int fold = 0;
  Obs neighbours;   // nearest training readings of the other folds
};

std::vector<CvPoint> cv_points(const Obs& obs, const std::vector<int>& fold, double spacing, const GpFitOptions& opt) {
  std::vector<CvPoint> out;
  if (opt.folds < 2) return out;
  // Scored where the map is meant to be used: near readings of the other folds.
  const double near_m = std::max(0.5, 1.5 * spacing);
  const size_t stride = std::max<size_t>(1, obs.size() / static_cast<size_t>(opt.cv_points));
  std::vector<std::pair<double, size_t>> d;
  for (size_t i = 0; i < obs.size(); i += stride) {
    d.clear();
    for (size_t j = 0; j < obs.size(); ++j)
      if (fold[j] != fold[i]) d.emplace_back(sq_dist(obs[i], obs[j]), j);
    if (d.empty()) continue;
    const size_t k = std::min<size_t>(static_cast<size_t>(opt.cv_neighbours), d.size());
    std::partial_sort(d.begin(), d.begin() + static_cast<std::ptrdiff_t>(k), d.end());
    if (d.front().first > near_m * near_m) continue;
    CvPoint p;
    p.held = obs[i];
    p.fold = fold[i];
    for (size_t q = 0; q < k; ++q) p.neighbours.push_back(obs[d[q].second]);
    out.push_back(std::move(p));
  }
  return out;
}

struct CvScore {
  double nlpd = std::numeric_limits<double>::infinity();
  std::vector<double> resid, var;   // of each scored reading (var: reading's predictive variance)
  std::vector<double> grad2;        // squared gradient of the predicted mean there (uT^2/m^2)
};

CvScore score(const std::vector<CvPoint>& pts, const GpHyper& h) {
  CvScore s;
  double sum = 0.0;
  for (const auto& p : pts) {
    GpPrediction pr;
    try {
      pr = ExactGp(p.neighbours, h).predict(p.held.x, p.held.y);
    } catch (const GpError&) {
      return s;
    }
    const double v = pr.sd_ut * pr.sd_ut + h.noise_sd_ut * h.noise_sd_ut + p.held.extra_var;
    const double r = p.held.value - pr.mean_ut;
    s.resid.push_back(r);
    s.var.push_back(v);
    s.grad2.push_back(pr.grad_x * pr.grad_x + pr.grad_y * pr.grad_y);
    sum += 0.5 * r * r / v + 0.5 * std::log(2 * std::numbers::pi * v);
  }
  s.nlpd = pts.empty() ? 0.0 : sum / static_cast<double>(pts.size());
  return s;
}

// The predictive variance of held-out reading i with the calibration's terms: an extra white
// variance b2, a position variance d2 (times the squared gradient), all scaled by k2.
double calibrated_var(const CvScore& s, size_t i, double b2, double d2, double k2) {
  return k2 * (s.var[i] + b2 + d2 * s.grad2[i]);
}

double inside_share(const CvScore& s, double b2, double d2 = 0.0, double k2 = 1.0) {
  size_t in = 0;
  for (size_t i = 0; i < s.resid.size(); ++i)
    if (std::abs(s.resid[i]) <= 1.959964 * std::sqrt(calibrated_var(s, i, b2, d2, k2))) ++in;
  return s.resid.empty() ? 1.0 : static_cast<double>(in) / static_cast<double>(s.resid.size());
}

double mean_nlpd(const CvScore& s, double b2, double d2, double k2 = 1.0) {
  double sum = 0.0;
  for (size_t i = 0; i < s.resid.size(); ++i) {
    const double v = calibrated_var(s, i, b2, d2, k2);
    sum += 0.5 * s.resid[i] * s.resid[i] / v + 0.5 * std::log(2 * std::numbers::pi * v);
  }
  return s.resid.empty() ? 0.0 : sum / static_cast<double>(s.resid.size());
}

struct Calibration {
  double extra_sd = 0.0;      // b
  double position_sd = 0.0;   // delta
  double scale = 1.0;         // k
};

// The held-out readings' predictive spread, calibrated in two steps. First its shape: the extra
// white sd b (a recording's offset) and the position sd delta (what a reading's position error costs
// where the field is steep) that maximise their likelihood, delta at most half a length-scale (the
// first-order propagation holds). Then its size: the one factor k on the whole predictive sd, within
// [1/2, 2], that puts `coverage` of them inside the interval (shrinking as well as growing); if 2 is
// not enough, b grows until it is.
Calibration calibrate(const CvScore& s, double noise_sd, double length_scale, double coverage) {
  Calibration c;
  if (s.resid.empty()) return c;
  const double d_max = 0.5 * length_scale;
  auto objective = [&](const std::vector<double>& x) {
    const double b = std::abs(x[0]), d = std::abs(x[1]);
    if (d > d_max) return 1e300;
    return mean_nlpd(s, b * b, d * d);
  };
  const double b0 = std::max(0.05, 0.3 * noise_sd), d0 = 0.05 * length_scale;
  const auto r = nelder_mead(objective, {b0, d0}, {b0, d0}, 120, 1e-7);
  // The optimum is often on a boundary (no extra sd, or no position error): take it there when the
  // simplex only crept towards it.
  std::vector<double> best = r.x;
  for (const std::vector<double>& x : {std::vector<double>{0.0, r.x[1]}, std::vector<double>{r.x[0], 0.0},
                                       std::vector<double>{0.0, 0.0}})
    if (objective(x) <= objective(best) + 1e-9) best = x;
  c.extra_sd = std::abs(best[0]);
  c.position_sd = std::abs(best[1]);
  const double b2 = c.extra_sd * c.extra_sd, d2 = c.position_sd * c.position_sd;
  constexpr double k_lo = 0.5, k_hi = 2.0;
  if (inside_share(s, b2, d2, k_lo * k_lo) >= coverage) {
    c.scale = k_lo;
  } else if (inside_share(s, b2, d2, k_hi * k_hi) >= coverage) {
    // The share inside grows with k: bisect for the smallest that reaches the target.
    double lo = k_lo, hi = k_hi;
    for (int it = 0; it < 50; ++it) {
      const double mid = 0.5 * (lo + hi);
      (inside_share(s, b2, d2, mid * mid) >= coverage ? hi : lo) = mid;
    }
    c.scale = hi;
  } else {
    c.scale = k_hi;
    double lo = b2, hi = std::max(1.0, 4 * b2);
    while (inside_share(s, hi, d2, k_hi * k_hi) < coverage && hi < 1e8) hi *= 4;
    for (int it = 0; it < 50; ++it) {
      const double mid = 0.5 * (lo + hi);
      (inside_share(s, mid, d2, k_hi * k_hi) >= coverage ? hi : lo) = mid;
    }
    c.extra_sd = std::sqrt(hi);
  }
  return c;
}

// The held-out readings predicted by the map itself, built on the other folds: the calibration is
// of the spread the map will report, not of the exact GP's.
CvScore map_score(const GpInput& in, const std::vector<int>& fold, const std::vector<CvPoint>& pts, const GpHyper& h) {
  CvScore s;
  std::vector<int> folds_used;
  for (const auto& p : pts)
    if (std::find(folds_used.begin(), folds_used.end(), p.fold) == folds_used.end()) folds_used.push_back(p.fold);
  for (int f : folds_used) {
    GpInput train;
    train.component = in.component;
    for (size_t i = 0; i < in.obs.size(); ++i)
      if (fold[i] != f) train.obs.push_back(in.obs[i]);
    try {
      validate_gp_input(train);
    } catch (const GpError&) {
      continue;
    }
    const GpFieldMap map(train, h);   // predict() is the field's; no reading noise in it
    for (const auto& p : pts) {
      if (p.fold != f) continue;
      const GpPrediction pr = map.predict(p.held.x, p.held.y);
      s.resid.push_back(p.held.value - pr.mean_ut);
      s.var.push_back(pr.sd_ut * pr.sd_ut + h.noise_sd_ut * h.noise_sd_ut + p.held.extra_var);
      s.grad2.push_back(pr.grad_x * pr.grad_x + pr.grad_y * pr.grad_y);
    }
  }
  return s;
}

}  // namespace

GpFit fit_gp(const GpInput& in, const GpFitOptions& opt) {
  validate_gp_input(in);
  const Obs& obs = in.obs;
  double mean = 0.0;
  for (const auto& o : obs) mean += o.value;
  mean /= static_cast<double>(obs.size());
  double var = 0.0;
  for (const auto& o : obs) var += (o.value - mean) * (o.value - mean);
  const double sd_y = std::sqrt(var / static_cast<double>(obs.size()));
  Bounds b;
  for (const auto& o : obs) b.extend({o.x, o.y});
  const double extent = std::max({b.width(), b.height(), 1e-3});
  const double nn_spacing = typical_spacing(obs);
  const double spacing = std::max(nn_spacing, extent * 1e-4);

  const std::vector<Obs> blocks = likelihood_blocks(obs, opt);
  const std::vector<int> fold = assign_folds(obs, in.groups, std::max(1, opt.folds));
  const std::vector<CvPoint> cv = cv_points(obs, fold, nn_spacing, opt);

  GpFit fit;
  fit.cv_points = static_cast<int>(cv.size());
  CvScore best_score;
  double best_key = std::numeric_limits<double>::infinity();
  // Length-scales from a few reading spacings to the floor's size; signal sd up to ten times the data's.
  const double lo_l = std::log(std::max(spacing, 1e-3)), hi_l = std::log(2.0 * extent);
  const double hi_sf = std::log(10.0 * sd_y + 1.0), lo_sf = std::log(1e-3);
  for (GpKernel kernel : opt.kernels) {
    // Each noise level starts from the previous level's optimum (the ladder changes it gently).
    std::vector<double> x0{std::log(std::max(sd_y, 1e-2)), std::log(std::clamp(extent / 8, spacing * 2, extent))};
    double step = 0.7;
    for (double noise : opt.noise_ladder_ut) {
      GpHyper h;
      h.kernel = kernel;
      h.mean_ut = mean;
      h.noise_sd_ut = noise;
      auto objective = [&](const std::vector<double>& x) {
        if (x[0] < lo_sf || x[0] > hi_sf || x[1] < lo_l || x[1] > hi_l) return 1e300;
        GpHyper t = h;
        t.signal_sd_ut = std::exp(x[0]);
        t.length_scale_m = std::exp(x[1]);
        const double ll = block_log_likelihood(blocks, t);
        return std::isfinite(ll) ? -ll : 1e300;
      };
      const auto r = nelder_mead(objective, x0, {step, step}, 40);
      x0 = r.x;
      step = 0.3;
      h.signal_sd_ut = std::exp(r.x[0]);
      h.length_scale_m = std::exp(r.x[1]);
      GpCandidate c{h, -r.value, 0.0};
      CvScore s;
      if (!cv.empty()) {
        s = score(cv, h);
        c.cv_nlpd = s.nlpd;
      }
      fit.candidates.push_back(c);
      // With too few held-out readings to cross-validate, the likelihood decides alone.
      const double key = cv.empty() ? r.value : s.nlpd;
      if (key < best_key) {
        best_key = key;
        fit.hyper = h;
        fit.log_likelihood = c.log_likelihood;
        fit.cv_nlpd = c.cv_nlpd;
        best_score = std::move(s);
      }
    }
  }
  if (!std::isfinite(best_key)) throw GpError("no GP model could be fitted to these readings");

  fit.hyper.reading_sd_ut = in.reading_sd_ut;
  if (!cv.empty()) best_score = map_score(in, fold, cv, fit.hyper);
  if (!best_score.resid.empty()) {
    double ss = 0.0;
    for (double r : best_score.resid) ss += r * r;
    fit.cv_rmse_ut = std::sqrt(ss / static_cast<double>(best_score.resid.size()));
    fit.cv_coverage_before = inside_share(best_score, 0.0);
    const Calibration c = calibrate(best_score, fit.hyper.noise_sd_ut, fit.hyper.length_scale_m, opt.coverage);
    fit.cv_coverage_after =
        inside_share(best_score, c.extra_sd * c.extra_sd, c.position_sd * c.position_sd, c.scale * c.scale);
    // The factor scales every variance of the model: the signal's and the noise's together leave the
    // mean as it is (the readings' own extra_var and the reading sd are measured, not scaled).
    GpHyper& h = fit.hyper;
    h.signal_sd_ut *= c.scale;
    h.noise_sd_ut *= c.scale;
    h.calibration_sd_ut = c.scale * c.extra_sd;
    h.position_sd_m = c.scale * c.position_sd;
    fit.calibration_scale = c.scale;
  }
  return fit;
}

}  // namespace lodestone
