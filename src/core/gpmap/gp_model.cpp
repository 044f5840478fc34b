#include "gpmap/gp_model.h"

#include <cmath>
#include <numbers>

namespace lodestone {

std::string_view gp_kernel_key(GpKernel k) {
  return k == GpKernel::SquaredExponential ? "se" : "matern32";
}

std::optional<GpKernel> gp_kernel_from_key(std::string_view key) {
  if (key == "se") return GpKernel::SquaredExponential;
  if (key == "matern32") return GpKernel::Matern32;
  return std::nullopt;
}

double gp_covariance(const GpHyper& h, double r) {
  const double s2 = h.signal_sd_ut * h.signal_sd_ut;
  const double u = r / h.length_scale_m;
  if (h.kernel == GpKernel::SquaredExponential) return s2 * std::exp(-0.5 * u * u);
  const double a = std::sqrt(3.0) * u;
  return s2 * (1.0 + a) * std::exp(-a);
}

double gp_covariance_slope(const GpHyper& h, double r) {
  const double s2 = h.signal_sd_ut * h.signal_sd_ut;
  const double l2 = h.length_scale_m * h.length_scale_m;
  const double u = r / h.length_scale_m;
  if (h.kernel == GpKernel::SquaredExponential) return -s2 / l2 * std::exp(-0.5 * u * u);
  return -3.0 * s2 / l2 * std::exp(-std::sqrt(3.0) * u);
}

double gp_spectral_density(const GpHyper& h, double omega) {
  const double s2 = h.signal_sd_ut * h.signal_sd_ut;
  const double l = h.length_scale_m;
  constexpr double pi = std::numbers::pi;
  if (h.kernel == GpKernel::SquaredExponential) return s2 * 2.0 * pi * l * l * std::exp(-0.5 * omega * omega * l * l);
  // Matern nu = 3/2 in two dimensions: s2 * 4 pi * Gamma(5/2)/Gamma(3/2) * 3^(3/2) / l^3 * (3/l^2 + w^2)^(-5/2).
  const double a = 3.0 / (l * l) + omega * omega;
  return s2 * 6.0 * pi * std::pow(3.0, 1.5) / (l * l * l) * std::pow(a, -2.5);
}

double gp_frequency_cutoff(const GpHyper& h) {
  // Kept share of the prior variance: SE 1 - exp(-c^2/2) = 99.8 % at c = 3.5; Matern 3/2
  // 1 - (3/(3+c^2))^1.5 = 96.5 % at c = 5. The map models what is dropped as a short-range residual
  // process (gp_map.h); a higher cutoff for the Matern would need c ~ 20 to make the dropped part
  // negligible on a strong field (measured), some 16 times the basis.
  return (h.kernel == GpKernel::SquaredExponential ? 3.5 : 5.0) / h.length_scale_m;
}

double gp_truncated_share(const GpHyper& h) {
  const double c = gp_frequency_cutoff(h) * h.length_scale_m;
  if (h.kernel == GpKernel::SquaredExponential) return std::exp(-0.5 * c * c);
  return std::pow(3.0 / (3.0 + c * c), 1.5);
}

}  // namespace lodestone
