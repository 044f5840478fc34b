// Calibration quality computed from the samples (never in a paint routine): fit error, field
// strength against the expected local field, gaps over 100 equal-area regions, variance and wobble.
#pragma once

#include <optional>
#include <span>
#include <vector>

#include "calibration/calibration.h"
#include "calibration/circle_fit.h"

namespace lodestone {

inline constexpr double kDemoSiteFieldUt = 48.7;  // the demo site's Earth field (DemoField::earth_field)

struct QualityParams {
  int regions = 100;                 // MotionCal's coverage sphere (notes A3)
  double min_field_ut = 22.0;        // MotionCal's accepted |B| range (notes A3): Earth's field spans ~22-67 uT
  double max_field_ut = 67.0;
  std::optional<double> expected_field_ut;  // the local field when known, e.g. kDemoSiteFieldUt
  // ours: Table III's two sensors agree within 2.3 % after calibration; 15 % leaves room for a
  // steel-framed building while still catching a wrong gain or a magnet near the sensor.
  double expected_tolerance_pct = 15.0;
  int circle_sectors = 36;           // ours: 10 deg sectors for planar rotations
};

enum class CoverageKind { Sphere, Circle };

struct QualityMetrics {
  CoverageKind coverage = CoverageKind::Sphere;
  double fit_error_pct = 0.0;        // 100 * RMS(|corrected| - field) / field
  double residual_rms_ut = 0.0;
  double field_ut = 0.0;
  // A circle's radius is the in-plane field only, so neither field check applies to it.
  bool field_checked = true;
  bool field_in_range = true;        // within [min_field_ut, max_field_ut]
  std::optional<double> expected_field_ut;
  std::optional<double> field_deviation_pct;  // 100 (field - expected) / expected
  bool field_matches_expected = true;         // |deviation| <= tolerance, or no expectation
  // Sphere: MotionCal's weights over the 100 regions (1 empty, 0.2 one sample, 0.01 two; notes A3).
  // Circle: the same weights over the angular sectors, scaled to %.
  double gaps_pct = 100.0;
  double variance_pct = 0.0;         // 100 * std(|corrected|) / mean(|corrected|)
  // 100 * |mean over occupied regions of (region centroid - mean radius * region centre)| / mean
  // radius: a residual centring error, near 0 when the offset is right and the coverage even.
  // Regions are assigned by corrected direction, so an offset error d shows radially: about
  // |d| / 3 of the field for full coverage (a 5 uT error at 48.7 uT reads ~3.4 %).
  double wobble_pct = 0.0;
  std::vector<int> region_counts;    // samples per region (per sector for a circle), for coverage views
  std::optional<AngularCoverage> plane_coverage;  // circle only

  bool field_ok() const { return !field_checked || (field_in_range && field_matches_expected); }
};

// Metrics of `calibration` over the raw points it was fitted to (any 3-D model).
QualityMetrics sphere_quality(std::span<const Vec3> raw, const Calibration& calibration,
                              const QualityParams& params = {});
// Metrics of a planar rotation over its in-plane coordinates.
QualityMetrics circle_quality(std::span<const Vec3> raw, const CircleFit& fit, const QualityParams& params = {});

// MotionCal's weighted gap count over `counts` (one per region), as % of the number of regions.
double weighted_gaps_pct(std::span<const int> counts);

}  // namespace lodestone
