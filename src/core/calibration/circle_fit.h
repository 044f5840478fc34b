// Hard-iron calibration from a planar rotation, as in the paper's Figures 2-3: rotating the sensor
// about one of its axes traces a circle in the other two; its centre is the in-plane offset.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <span>
#include <string_view>

#include <Eigen/Core>

#include "calibration/calibration.h"
#include "calibration/calibration_error.h"
#include "calibration/levenberg_marquardt.h"

namespace lodestone {

using Vec2 = Eigen::Vector2d;

// The plane of the two sensor axes that move; the rotation is about the third (XY: about z').
enum class RotationPlane { XY, XZ, YZ };
std::string_view plane_key(RotationPlane p);                  // "xy", "xz", "yz"
std::optional<RotationPlane> plane_from_key(std::string_view key);
std::array<int, 2> in_plane_axes(RotationPlane p);            // XY -> {0, 1}
int rotation_axis(RotationPlane p);                           // XY -> 2

inline constexpr std::size_t kCircleMinSamples = 30;  // ours: 10 per parameter, MotionCal's ratio for its 4-element fit

// How much of the circle a planar rotation swept, in equal angular sectors about the fitted centre.
struct AngularCoverage {
  int sectors = 0;
  int occupied = 0;                // sectors with at least one sample
  double covered_pct = 0.0;        // 100 * occupied / sectors
  double largest_gap_deg = 0.0;    // widest run of empty sectors
  // MotionCal's gap weights (1 empty, 0.2 one sample, 0.01 two; notes A3) over the sectors, in %.
  double gaps_pct = 100.0;
};
AngularCoverage angular_coverage(std::span<const Vec2> points, const Vec2& centre, int sectors = 36);

struct CircleFitOptions {
  std::optional<RotationPlane> plane;  // nullopt: normal to the sensor axis along which the data vary least
  double max_thickness = 0.3;          // ours: out-of-plane spread / in-plane spread above which it is no planar rotation
  // ours: the in-plane centre is biased by (axial field) * sin(tilt); 10 deg with ~45 uT axial field
  // would be ~8 uT, so the limit is a gross-error stop and axis_tilt_deg is reported for the user.
  double max_axis_tilt_deg = 10.0;
  // ours: a stuck axis under free rotation fills a disc, not a ring (fit error ~40 %); 10 % soft
  // iron in a true planar rotation stays below ~8 %.
  double max_fit_error_pct = 20.0;
  int sectors = 36;                    // ours: 10 deg sectors for the per-plane coverage
  bool refine = true;                  // geometric refinement of the algebraic (Kasa) circle
  LmOptions lm;
};

struct CircleFit {
  RotationPlane plane = RotationPlane::XY;
  Vec2 centre = Vec2::Zero();          // offset of the two in-plane axes, uT
  double radius_ut = 0.0;              // in-plane field strength
  double out_of_plane_mean_ut = 0.0;   // mean of the rotation axis' reading (its field + its unknown offset)
  double out_of_plane_std_ut = 0.0;
  double axis_tilt_deg = 0.0;          // angle between the rotation axis and the sensor axis
  double rms_residual_ut = 0.0;        // RMS of |p - centre| - radius
  double fit_error_pct = 0.0;          // 100 * rms / radius
  Vec2 centre_std_ut = Vec2::Zero();
  AngularCoverage coverage;
  int lm_iterations = 0;
  std::size_t samples = 0;

  // Offset with the rotation axis' component unknown (0, offset_known false).
  Calibration calibration() const;
};

// Throws CalibrationError (TooFewSamples, NonFinite, StuckAxis, NotPlanar, AxisTilted, NotEllipsoid).
// The rotation axis may be constant (it is for a noise-free planar rotation); the two in-plane axes may not.
CircleFit fit_circle(std::span<const Vec3> points, const CircleFitOptions& options = {});

// The paper's full procedure: rotations about x', y' and z' each give two offset components, which
// are averaged per axis; the field follows from each plane's radius and its corrected axial reading.
// Needs fits of at least two different planes (else TooFewSamples) so every axis is covered.
Calibration combine_circle_fits(std::span<const CircleFit> fits);

}  // namespace lodestone
