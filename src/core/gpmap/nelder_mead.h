// A small derivative-free minimiser for the GP's two or three log hyper-parameters. Hand-written:
// the problem is tiny (a handful of dimensions, a few dozen evaluations) and no Debian library
// offers a plain Nelder-Mead without pulling in a larger optimisation framework.
#pragma once

#include <algorithm>
#include <functional>
#include <vector>

namespace lodestone {

struct NelderMeadResult {
  std::vector<double> x;
  double value = 0.0;
  int evaluations = 0;
};

// Minimises f from x0 with initial steps `step` (same size as x0); stops after max_evals or when
// the simplex's values agree to tol.
inline NelderMeadResult nelder_mead(const std::function<double(const std::vector<double>&)>& f,
                                    std::vector<double> x0, const std::vector<double>& step, int max_evals,
                                    double tol = 1e-4) {
  const size_t n = x0.size();
  std::vector<std::vector<double>> p(n + 1, x0);
  std::vector<double> fv(n + 1);
  int evals = 0;
  auto eval = [&](const std::vector<double>& x) { ++evals; return f(x); };
  for (size_t i = 0; i < n; ++i) p[i + 1][i] += step[i];
  for (size_t i = 0; i <= n; ++i) fv[i] = eval(p[i]);
  std::vector<size_t> order(n + 1);
  while (evals < max_evals) {
    for (size_t i = 0; i <= n; ++i) order[i] = i;
    std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return fv[a] < fv[b]; });
    const size_t best = order[0], worst = order[n], second = order[n - 1];
    if (std::abs(fv[worst] - fv[best]) <= tol * (1.0 + std::abs(fv[best]))) break;
    std::vector<double> c(n, 0.0);
    for (size_t i = 0; i <= n; ++i)
      if (i != worst)
        for (size_t d = 0; d < n; ++d) c[d] += p[i][d] / static_cast<double>(n);
    auto along = [&](double t) {
      std::vector<double> x(n);
      for (size_t d = 0; d < n; ++d) x[d] = c[d] + t * (p[worst][d] - c[d]);
      return x;
    };
    const auto xr = along(-1.0);
    const double fr = eval(xr);
    if (fr < fv[best]) {
      const auto xe = along(-2.0);
      const double fe = eval(xe);
      if (fe < fr) { p[worst] = xe; fv[worst] = fe; } else { p[worst] = xr; fv[worst] = fr; }
    } else if (fr < fv[second]) {
      p[worst] = xr;
      fv[worst] = fr;
    } else {
      const auto xc = along(fr < fv[worst] ? -0.5 : 0.5);
      const double fc = eval(xc);
      if (fc < std::min(fr, fv[worst])) {
        p[worst] = xc;
        fv[worst] = fc;
      } else {
        for (size_t i = 0; i <= n; ++i) {
          if (i == best) continue;
          for (size_t d = 0; d < n; ++d) p[i][d] = p[best][d] + 0.5 * (p[i][d] - p[best][d]);
          fv[i] = eval(p[i]);
        }
      }
    }
  }
  const size_t best = static_cast<size_t>(std::min_element(fv.begin(), fv.end()) - fv.begin());
  return {p[best], fv[best], evals};
}

}  // namespace lodestone
