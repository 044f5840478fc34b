# Tests of core/calibration.
lodestone_gtest(test_core_calibration
  test_sphere_fit.cpp
  test_ellipsoid_fit.cpp
  test_circle_fit.cpp
  test_quality.cpp
  test_calibrator.cpp
  test_tilt_compensation.cpp
  test_apply_calibration.cpp
)
target_include_directories(test_core_calibration PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
