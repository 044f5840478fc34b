// The Gaussian-process field model shared by the exact GP, the hyper-parameter fit and the tiled
// reduced-rank map: one scalar field component f(x, y) ~ GP(mean, k) with a stationary kernel, and
// the noise terms that turn the field's uncertainty into the spread of a new reading.
#pragma once

#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

namespace lodestone {

// Bad input to a GP map (too few readings, all at one point, non-finite positions): the message
// says what is wrong; no map is made.
struct GpError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

enum class GpKernel { SquaredExponential, Matern32 };
std::string_view gp_kernel_key(GpKernel k);  // "se", "matern32"
std::optional<GpKernel> gp_kernel_from_key(std::string_view key);

struct GpHyper {
  GpKernel kernel = GpKernel::SquaredExponential;
  double mean_ut = 0.0;            // constant prior mean of the field
  double signal_sd_ut = 1.0;       // prior sd of the field about its mean
  double length_scale_m = 1.0;
  double noise_sd_ut = 0.5;        // white noise of one observation (sensor and sub-length-scale error)
  // Extra spread of a new reading found by cross-validation on the database itself (readings of one
  // time segment or walk predicted from the others): what white noise does not explain, such as a
  // recording's offset or its position error. 0 when the noise term already covers it.
  double calibration_sd_ut = 0.0;
  // Sensor noise of one new reading that the observations do not carry (a fingerprint is a mean of
  // many samples, a reading is one sample): the median within-capture sd; 0 for walk readings.
  double reading_sd_ut = 0.0;
  // Position error of a new reading relative to the database's frame (tracker drift between passes,
  // a fingerprint placed in the wrong spot), found by the same cross-validation: where the field is
  // steep it moves the reading by |grad f| * position_sd (a noisy-input GP, McHutchon and Rasmussen
  // 2011, to first order). 0: positions exact.
  double position_sd_m = 0.0;

  // Variance a new reading adds to the field's predictive variance (uT^2), apart from its position
  // error (GpFieldMap::reading_sd adds that, from the field's gradient there).
  double reading_noise_var() const {
    return noise_sd_ut * noise_sd_ut + calibration_sd_ut * calibration_sd_ut + reading_sd_ut * reading_sd_ut;
  }
};

// k(r) for two points r metres apart (uT^2).
double gp_covariance(const GpHyper& h, double r);
// k'(r) / r (uT^2/m^2), finite at r = 0: the gradient of k(|x - x'|) with respect to x is this
// times (x - x').
double gp_covariance_slope(const GpHyper& h, double r);
// Spectral density of the 2-D kernel at angular frequency omega (rad/m), normalised so that its
// integral over the plane divided by (2 pi)^2 is signal_sd^2.
double gp_spectral_density(const GpHyper& h, double omega);
// The angular frequency beyond which the kernel's spectrum is dropped by the reduced-rank map.
double gp_frequency_cutoff(const GpHyper& h);
// Share of the prior variance beyond gp_frequency_cutoff (of the continuous spectrum): 0.2 % for
// the squared exponential, 3.5 % for the Matern 3/2, whose spectrum falls only as omega^-5.
double gp_truncated_share(const GpHyper& h);

}  // namespace lodestone
