// Fit error, field checks, coverage gaps, variance and wobble for sphere and circle calibrations,
// all from the corrected samples so that every model is judged on the same footing.
#include "calibration/quality_metrics.h"

#include <cmath>
#include <numbers>

#include "calibration/sphere_regions.h"

namespace lodestone {

namespace {

struct RadialStats {
  double mean = 0.0, sd = 0.0, rms_about_field = 0.0;
};

template <class Radius>
RadialStats radial_stats(std::size_t n, double field, Radius radius) {
  RadialStats s;
  if (n == 0) return s;
  double sum = 0.0, ss = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double r = radius(i);
    sum += r;
    ss += (r - field) * (r - field);
  }
  s.mean = sum / static_cast<double>(n);
  double var = 0.0;
  for (std::size_t i = 0; i < n; ++i) var += (radius(i) - s.mean) * (radius(i) - s.mean);
  s.sd = std::sqrt(var / static_cast<double>(n));
  s.rms_about_field = std::sqrt(ss / static_cast<double>(n));
  return s;
}

void check_field(QualityMetrics& q, const QualityParams& p) {
  q.field_in_range = q.field_ut >= p.min_field_ut && q.field_ut <= p.max_field_ut;
  q.expected_field_ut = p.expected_field_ut;
  if (p.expected_field_ut && *p.expected_field_ut > 0) {
    q.field_deviation_pct = 100.0 * (q.field_ut - *p.expected_field_ut) / *p.expected_field_ut;
    q.field_matches_expected = std::abs(*q.field_deviation_pct) <= p.expected_tolerance_pct;
  }
}

}  // namespace

double weighted_gaps_pct(std::span<const int> counts) {
  if (counts.empty()) return 100.0;
  double w = 0.0;
  for (int c : counts) w += c <= 0 ? 1.0 : c == 1 ? 0.2 : c == 2 ? 0.01 : 0.0;
  return 100.0 * w / static_cast<double>(counts.size());
}

QualityMetrics sphere_quality(std::span<const Vec3> raw, const Calibration& calibration, const QualityParams& params) {
  QualityMetrics q;
  q.coverage = CoverageKind::Sphere;
  q.field_ut = calibration.field_ut;
  std::vector<Vec3> u(raw.size());
  for (std::size_t i = 0; i < raw.size(); ++i) u[i] = calibration.matrix * (raw[i] - calibration.offset);
  const RadialStats rs = radial_stats(u.size(), calibration.field_ut, [&](std::size_t i) { return u[i].norm(); });
  q.residual_rms_ut = rs.rms_about_field;
  q.fit_error_pct = calibration.field_ut > 0 ? 100.0 * rs.rms_about_field / calibration.field_ut : 100.0;
  q.variance_pct = rs.mean > 0 ? 100.0 * rs.sd / rs.mean : 100.0;

  const SphereRegions regions(params.regions);
  q.region_counts.assign(static_cast<std::size_t>(regions.count()), 0);
  std::vector<Vec3> centroid(q.region_counts.size(), Vec3::Zero());
  for (const auto& p : u) {
    const int r = regions.region_of(p);
    if (r < 0) continue;
    ++q.region_counts[static_cast<std::size_t>(r)];
    centroid[static_cast<std::size_t>(r)] += p;
  }
  q.gaps_pct = weighted_gaps_pct(q.region_counts);
  Vec3 offset = Vec3::Zero();
  int occupied = 0;
  for (int r = 0; r < regions.count(); ++r) {
    const int c = q.region_counts[static_cast<std::size_t>(r)];
    if (c == 0) continue;
    offset += centroid[static_cast<std::size_t>(r)] / c - rs.mean * regions.centre(r);
    ++occupied;
  }
  q.wobble_pct = occupied > 0 && rs.mean > 0 ? 100.0 * (offset / occupied).norm() / rs.mean : 100.0;
  check_field(q, params);
  return q;
}

QualityMetrics circle_quality(std::span<const Vec3> raw, const CircleFit& fit, const QualityParams& params) {
  QualityMetrics q;
  q.coverage = CoverageKind::Circle;
  q.field_ut = fit.radius_ut;
  q.field_checked = false;
  const auto ax = in_plane_axes(fit.plane);
  std::vector<Vec2> d(raw.size());
  for (std::size_t i = 0; i < raw.size(); ++i) d[i] = Vec2(raw[i][ax[0]], raw[i][ax[1]]) - fit.centre;
  const RadialStats rs = radial_stats(d.size(), fit.radius_ut, [&](std::size_t i) { return d[i].norm(); });
  q.residual_rms_ut = rs.rms_about_field;
  q.fit_error_pct = fit.radius_ut > 0 ? 100.0 * rs.rms_about_field / fit.radius_ut : 100.0;
  q.variance_pct = rs.mean > 0 ? 100.0 * rs.sd / rs.mean : 100.0;

  const int sectors = std::max(params.circle_sectors, 1);
  const double width = 2.0 * std::numbers::pi / sectors;
  q.region_counts.assign(static_cast<std::size_t>(sectors), 0);
  std::vector<Vec2> centroid(q.region_counts.size(), Vec2::Zero());
  for (const auto& p : d) {
    double a = std::atan2(p.y(), p.x());
    if (a < 0) a += 2.0 * std::numbers::pi;
    const auto k = static_cast<std::size_t>(std::min(static_cast<int>(a / width), sectors - 1));
    ++q.region_counts[k];
    centroid[k] += p;
  }
  q.gaps_pct = weighted_gaps_pct(q.region_counts);
  Vec2 offset = Vec2::Zero();
  int occupied = 0;
  for (int k = 0; k < sectors; ++k) {
    const int c = q.region_counts[static_cast<std::size_t>(k)];
    if (c == 0) continue;
    const double a = (k + 0.5) * width;
    offset += centroid[static_cast<std::size_t>(k)] / c - rs.mean * Vec2(std::cos(a), std::sin(a));
    ++occupied;
  }
  q.wobble_pct = occupied > 0 && rs.mean > 0 ? 100.0 * (offset / occupied).norm() / rs.mean : 100.0;
  q.plane_coverage = angular_coverage(std::vector<Vec2>(d.begin(), d.end()), Vec2::Zero(), sectors);
  check_field(q, params);
  q.field_checked = false;
  return q;
}

}  // namespace lodestone
