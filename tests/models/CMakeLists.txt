# QtTest suites of the model layer (and, until tests/sensors exists, of the sample sources), run
# headless. Every QAbstractItemModel is checked with QAbstractItemModelTester.

# lodestone_model_test(NAME SOURCES...): a QtTest program linked to the models, registered with CTest.
function(lodestone_model_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE lodestone_models Qt6::Test lodestone_flags)
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen"
                       LABELS Widget TIMEOUT 120)
endfunction()

lodestone_model_test(test_project_model test_project_model.cpp)
lodestone_model_test(test_fingerprint_table_model test_fingerprint_table_model.cpp)
lodestone_model_test(test_evaluation_model test_evaluation_model.cpp)
lodestone_model_test(test_field_statistics_model test_field_statistics_model.cpp)
lodestone_model_test(test_heatmap_model test_heatmap_model.cpp)
lodestone_model_test(test_gp_map_store test_gp_map_store.cpp)  # GP maps: reuse, refit, the file cache, heatmap views
lodestone_model_test(test_survey_guidance_model test_survey_guidance_model.cpp)
lodestone_model_test(test_floor_plan_model test_floor_plan_model.cpp)
lodestone_model_test(test_sample_sources test_sample_sources.cpp)
lodestone_model_test(test_live_localization_model test_live_localization_model.cpp)
lodestone_model_test(test_live_localization_behaviour test_live_localization_behaviour.cpp)
lodestone_model_test(test_source_manager test_source_manager.cpp)
lodestone_model_test(test_plan_editor test_plan_editor.cpp)
lodestone_model_test(test_plan_frame test_plan_frame.cpp)  # axis, re-frame of walks in one transaction, Add floor
lodestone_model_test(test_database_export test_database_export.cpp)  # File > Export database..., the geo-reference
lodestone_model_test(test_calibration_wizard test_calibration_wizard.cpp)
lodestone_model_test(test_calibration_storage test_calibration_storage.cpp)
lodestone_model_test(test_calibration_uploader test_calibration_uploader.cpp)
lodestone_model_test(test_sensor_monitor_model test_sensor_monitor_model.cpp)
lodestone_model_test(test_sensor_diagnostics_models test_sensor_diagnostics_models.cpp)
lodestone_model_test(test_survey_model test_survey_model.cpp)
target_compile_definitions(test_survey_model PRIVATE
  LODESTONE_RECORDER_HELPER="$<TARGET_FILE:survey_recorder_helper>")  # another process, for the lock
add_dependencies(test_survey_model survey_recorder_helper)
lodestone_model_test(test_slam_model test_slam_model.cpp)
target_compile_definitions(test_slam_model PRIVATE LODESTONE_DATASETS="${LODESTONE_DATASETS}")
