# Core unit tests (no Qt).
lodestone_gtest(test_core_field test_field_components.cpp test_geometry.cpp test_walk.cpp)
lodestone_gtest(test_core_fingerprint test_measurement_model.cpp test_evaluation.cpp test_db_builder.cpp)
lodestone_gtest(test_core_real_data test_real_data.cpp)
lodestone_gtest(test_core_sim test_demo_site.cpp test_field_raster.cpp)
lodestone_gtest(test_core_routes test_route_table.cpp test_evaluation_report.cpp)  # Table XI, Figure 15, the report
lodestone_gtest(test_core_real_route test_real_route.cpp)  # a real mall walk against the other walks of its floor
lodestone_gtest(test_core_plan test_plan_scale.cpp)
lodestone_gtest(test_core_text test_message.cpp)  # keyed messages the GUI translates
add_subdirectory(io)
add_subdirectory(ratslam)
add_subdirectory(motion)
add_subdirectory(tracking)
add_subdirectory(calibration)
add_subdirectory(protocols)
add_subdirectory(survey)
add_subdirectory(diagnostics)
add_subdirectory(gpmap)

# The layer rule: a Qt include inside src/core must fail to compile. The probe is a target that is
# never built by default; the test builds it and expects the build to fail.
add_library(core_qt_probe OBJECT EXCLUDE_FROM_ALL qt_include_probe.cpp)
target_link_libraries(core_qt_probe PRIVATE lodestone_core)
add_test(NAME core_rejects_qt_includes
         COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target core_qt_probe)
set_tests_properties(core_rejects_qt_includes PROPERTIES
  PASS_REGULAR_EXPRESSION "QtCore/QString: No such file" LABELS Unit)
