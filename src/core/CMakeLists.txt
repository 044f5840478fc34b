# lodestone_core: everything that computes, in plain C++20 with Eigen and SQLite only. No Qt: the
# Qt include directories are never on this target's path, so a Qt include fails to compile
# (tests/core/CMakeLists.txt proves it with a probe build that must fail).
add_library(lodestone_core STATIC
  field/field_components.cpp
  field/raw_sample.cpp
  field/field_raster.cpp
  field/colormap.cpp
  field/difference_map.cpp
  fingerprint/fingerprint.cpp
  fingerprint/fingerprint_db.cpp
  fingerprint/measurement_model.cpp
  fingerprint/localizer.cpp
  fingerprint/evaluation.cpp
  fingerprint/db_builder.cpp
  fingerprint/field_statistics.cpp
  fingerprint/route_table.cpp
  fingerprint/route_profile.cpp
  survey/geometry.cpp
  survey/site.cpp
  survey/walk.cpp
  survey/project.cpp
  survey/unsurveyed_cells.cpp
  survey/survey_grid.cpp
  survey/capture_statistics.cpp
  survey/walk_recorder.cpp
  survey/plan_scale.cpp
  survey/site_summary.cpp
  survey/site_overlap.cpp
  sim/demo_site.cpp
  sim/robot_run.cpp
  sim/walking_imu.cpp
  motion/odometry.cpp
  text/message.cpp
)
# core/io, core/ratslam and core/calibration list their sources in their own files.
include(io/sources.cmake)
include(ratslam/sources.cmake)
include(calibration/sources.cmake)
include(protocols/sources.cmake)
include(diagnostics/sources.cmake)
include(report/sources.cmake)
include(gpmap/sources.cmake)
include(tracking/sources.cmake)
target_include_directories(lodestone_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(lodestone_core PUBLIC Eigen3::Eigen SQLite::SQLite3 PRIVATE lodestone_flags)
set_target_properties(lodestone_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
