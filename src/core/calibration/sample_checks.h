// Input checks shared by every fit: finite values, minimum counts, stuck axes and the shape of the
// point cloud (planar or not), each failing with a CalibrationError that says what to do instead.
#pragma once

#include <cstddef>
#include <span>
#include <string_view>
#include <vector>

#include "calibration/calibration_error.h"
#include "field/raw_sample.h"

namespace lodestone {

// The magnetometer vectors of `samples`. A NaN or infinite vector throws NonFinite (with its index)
// unless `skip_non_finite`, in which case it is dropped and counted in *skipped.
std::vector<Vec3> magnetometer_points(std::span<const RawSample> samples, bool skip_non_finite = false,
                                      std::size_t* skipped = nullptr);
// Throws NonFinite for the first non-finite point.
void require_finite(std::span<const Vec3> points);
// Throws TooFewSamples: "<what> needs at least <minimum> samples, got <n>".
void require_samples(std::size_t n, std::size_t minimum, std::string_view what);

struct StuckAxisParams {
  double min_std_ut = 0.05;        // ours: a rotated axis swings by tens of uT; 0.05 is a tenth of the noise (Table III)
  double max_repeat_fraction = 0.5;  // ours: a frozen register repeats one value; quantisation alone never reaches half
};
// Throws StuckAxis when a sensor axis in `axes` (bit k = axis k) barely moves or repeats one value.
void require_live_axes(std::span<const Vec3> points, unsigned axes = 0b111, const StuckAxisParams& params = {});

// The principal spread of a point cloud: how flat it is and along which direction.
struct PointSpread {
  Vec3 mean = Vec3::Zero();
  Vec3 std_along_axes = Vec3::Zero();     // sqrt of the covariance eigenvalues, ascending
  Vec3 normal = Vec3::UnitZ();            // eigenvector of the smallest eigenvalue
  // sqrt(lambda_min / lambda_max): 1 for a sphere, ~0.5 for a half sphere, ~noise/radius for a plane.
  double thickness = 0.0;
};
PointSpread point_spread(std::span<const Vec3> points);

// Everything a sphere or ellipsoid fit needs before it starts: finite points, at least `minimum`,
// three live axes, and a cloud thicker than `min_thickness` (a plane fixes no offset along its normal).
// Returns the spread so the fit can reuse its mean.
PointSpread require_surface_input(std::span<const Vec3> points, std::size_t minimum, std::string_view what,
                                  double min_thickness);

}  // namespace lodestone
