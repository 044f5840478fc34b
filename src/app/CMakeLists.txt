# The lodestone GUI. The pages, views and main window are a static library (lodestone_gui) so the
# offscreen tests in tests/app build the very same widgets; the executable is only main.cpp.
add_library(lodestone_gui STATIC
  main_window.cpp
  language.cpp
  calibration_page.cpp
  calibration_projection_view.cpp
  calibration_indicators.cpp
  floor_plan_page.cpp
  floor_plan_view.cpp
  floor_plan_tools.cpp
  geo_reference_dialog.cpp
  floor_plan_floors.cpp
  plan_axes_item.cpp
  heatmap_export.cpp
  statistics_page.cpp
  color_legend.cpp
  evaluation_page.cpp
  error_cdf_chart.cpp
  routes_page.cpp
  report_page.cpp
  localize_page.cpp
  localize_page_bars.cpp
  localize_readout.cpp
  posterior_layer.cpp
  sensor_page.cpp
  sensor_connect_panel.cpp
  sensor_live_view.cpp
  sensor_diagnostics_panel.cpp
  survey_page.cpp
  survey_page_boxes.cpp
  survey_page_guidance.cpp
  survey_cell_layer.cpp
  slam_page.cpp
  slam_map_view.cpp
  slam_match_charts.cpp
  slam_params_panel.cpp
)
target_include_directories(lodestone_gui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(lodestone_gui PUBLIC lodestone_models Qt6::Widgets Qt6::Charts PRIVATE lodestone_flags)

add_executable(lodestone main.cpp)
target_compile_definitions(lodestone PRIVATE LODESTONE_VERSION="${PROJECT_VERSION}")
target_link_libraries(lodestone PRIVATE lodestone_gui lodestone_flags)
install(TARGETS lodestone RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
