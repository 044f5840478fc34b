# Sources of core/calibration.
target_sources(lodestone_core PRIVATE
  calibration/calibration.cpp
  calibration/sample_checks.cpp
  calibration/fit_result.cpp
  calibration/sphere_fit.cpp
  calibration/ellipsoid_fit.cpp
  calibration/circle_fit.cpp
  calibration/sphere_regions.cpp
  calibration/quality_metrics.cpp
  calibration/acceptance_gate.cpp
  calibration/calibrator.cpp
  calibration/apply_calibration.cpp
  calibration/tilt_compensation.cpp
  calibration/synthetic_rotation.cpp
  calibration/calibration_record.cpp
  calibration/device_calibration.cpp
)
