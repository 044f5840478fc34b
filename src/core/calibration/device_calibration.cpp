// MotionCal packet content from a calibration, and echo comparison.
#include "calibration/device_calibration.h"

#include <cmath>

namespace lodestone {

namespace {
bool close(const Vec3& a, const Vec3& b, double tol) { return (a - b).cwiseAbs().maxCoeff() <= tol; }
}  // namespace

MotionCalCalibration to_motioncal(const Calibration& calibration) {
  MotionCalCalibration m;
  m.hard_iron_ut = calibration.offset;
  m.field_ut = calibration.field_ut;
  m.soft_iron = calibration.matrix;
  return m;
}

bool offsets_echo_matches(const MotionCalCalibration& sent, const CalibrationEcho& echo) {
  if (echo.kind != CalibrationEcho::Kind::Offsets) return false;
  return close(sent.hard_iron_ut, echo.hard_iron_ut, kEchoToleranceUt) &&
         std::abs(sent.field_ut - echo.field_ut) <= kEchoToleranceUt &&
         close(sent.accel_zero_g, echo.accel_zero_g, kEchoToleranceUt) &&
         close(sent.gyro_zero_rate, echo.gyro_zero_rate, kEchoToleranceUt);
}

bool soft_iron_echo_matches(const MotionCalCalibration& sent, const CalibrationEcho& echo) {
  if (echo.kind != CalibrationEcho::Kind::SoftIron) return false;
  return (sent.soft_iron - echo.soft_iron).cwiseAbs().maxCoeff() <= kEchoToleranceMatrix;
}

}  // namespace lodestone
