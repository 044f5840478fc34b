// Geometric residuals of a calibration over its samples, and the guard that refuses a fit whose
// offset the samples do not determine.
#include "calibration/fit_result.h"

#include <algorithm>
#include <cstdio>

#include "calibration/calibration_error.h"

namespace lodestone {

void fill_residuals(std::span<const Vec3> points, FitResult& fit) {
  const Calibration& c = fit.calibration;
  double ss = 0.0, worst = 0.0;
  for (const auto& p : points) {
    const double r = (c.matrix * (p - c.offset)).norm() - c.field_ut;
    ss += r * r;
    worst = std::max(worst, std::abs(r));
  }
  fit.samples = points.size();
  fit.rms_residual_ut = points.empty() ? 0.0 : std::sqrt(ss / static_cast<double>(points.size()));
  fit.max_residual_ut = worst;
  fit.fit_error_pct = c.field_ut > 0 ? 100.0 * fit.rms_residual_ut / c.field_ut : 0.0;
}

void require_determined_offset(const FitResult& fit, const FitOptions& options, std::string_view what) {
  const double worst = fit.offset_std_ut.maxCoeff();
  if (!(worst <= options.max_offset_std_ut)) {
    char buf[256];
    std::snprintf(buf, sizeof buf,
                  "%.*s: the samples do not determine the offset (standard error %.2f %.2f %.2f uT, limit %.2f); "
                  "rotate the sensor through more orientations",
                  static_cast<int>(what.size()), what.data(), fit.offset_std_ut.x(), fit.offset_std_ut.y(),
                  fit.offset_std_ut.z(), options.max_offset_std_ut);
    throw CalibrationError(CalibrationError::Code::IllConditioned, buf);
  }
}

}  // namespace lodestone
