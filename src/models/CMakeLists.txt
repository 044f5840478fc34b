# lodestone_models: the Qt model layer over core state (Qt Core and Gui only, never Widgets). Views
# talk to these models; the models own or borrow the core objects and emit the change signals.
add_library(lodestone_models STATIC
  project_model.cpp
  project_model_sites.cpp
  database_export.cpp
  gp_map_store.cpp
  core_text.cpp
  floor_plan_model.cpp
  heatmap_model.cpp
  fingerprint_table_model.cpp
  evaluation_model.cpp
  field_statistics_model.cpp
  component_names.cpp
  component_choice.cpp
  posterior_image.cpp
  live_localization_model.cpp
  source_manager.cpp
  route_model.cpp
  report_model.cpp
  plan_commands.cpp
  plan_editor.cpp
  site_statistics_model.cpp
  calibration_store.cpp
  calibration_plots.cpp
  calibration_uploader.cpp
  calibration_wizard.cpp
  sensor_monitor_model.cpp
  sensor_statistics_model.cpp
  diagnostics_static_test_model.cpp
  diagnostics_interference_model.cpp
  undo_commands.cpp
  capture_session.cpp
  survey_model.cpp
  survey_guidance_model.cpp
  survey_walk_model.cpp
  slam_input.cpp
  slam_model.cpp
)
target_include_directories(lodestone_models PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# Floor plans from PDF pages need Qt PDF (Debian: qt6-pdf-dev); without it the import says so.
find_package(Qt6 QUIET COMPONENTS Pdf)
if(TARGET Qt6::Pdf)
  target_link_libraries(lodestone_models PRIVATE Qt6::Pdf)
  target_compile_definitions(lodestone_models PRIVATE LODESTONE_HAVE_QTPDF=1)
else()
  target_compile_definitions(lodestone_models PRIVATE LODESTONE_HAVE_QTPDF=0)
endif()
target_link_libraries(lodestone_models
  PUBLIC lodestone_core lodestone_sensors Qt6::Core Qt6::Gui
  PRIVATE lodestone_flags)
target_link_libraries(lodestone_models PUBLIC lodestone_report)  # ReportModel renders through src/report
