# Offscreen QtTest of the GUI: every page on the demo project, its scene checked against the models
# and the core, and screenshots written to ${CMAKE_BINARY_DIR}/screenshots for review (and for
# scripts/screenshots, which copies them into the user guide and the AppStream metainfo).

# lodestone_app_test(NAME): NAME.cpp linked to the GUI library, registered with CTest, offscreen.
function(lodestone_app_test name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE lodestone_gui Qt6::Test lodestone_flags)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests/models)  # demo_fixture.h
  target_compile_definitions(${name} PRIVATE LODESTONE_SCREENSHOT_DIR="${CMAKE_BINARY_DIR}/screenshots"
                             LODESTONE_DATASETS="${LODESTONE_DATASETS}"
                             LODESTONE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen" LABELS Widget TIMEOUT 120)
endfunction()

lodestone_app_test(test_main_window)          # the window, its pages and the scene of the floor plan
lodestone_app_test(test_sensor_page)          # simulator by URI, charts, statistics, diagnostics, 200 Hz
lodestone_app_test(test_calibration_page)     # the wizard through its buttons on a replayed rotation
lodestone_app_test(test_floor_plan_page)      # scale by clicks, rooms, obstacles, undo, heatmap, export
lodestone_app_test(test_survey_page)          # three captures by click, undo, file and heatmap checked
lodestone_app_test(test_localize_page)        # simulator, active sensor and replayed walk localized live
lodestone_app_test(test_routes_report_pages)  # Table XI, routes over the plan, Figure 15, the report
lodestone_app_test(test_slam_page)            # the demo robot and a replayed Kok-Solin walk
lodestone_app_test(test_translations_gui)     # every page in Dutch, numbers in the Dutch locale
