# Offscreen QtTest of the GUI: the main window on the demo project, its scene checked against the
# core, and screenshots of every page written to ${CMAKE_BINARY_DIR}/screenshots for review.
add_executable(test_main_window test_main_window.cpp)
target_link_libraries(test_main_window PRIVATE lodestone_gui Qt6::Test lodestone_flags)
target_compile_definitions(test_main_window PRIVATE
  LODESTONE_SCREENSHOT_DIR="${CMAKE_BINARY_DIR}/screenshots")
add_test(NAME test_main_window COMMAND test_main_window)
set_tests_properties(test_main_window PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen"
                     LABELS Widget TIMEOUT 120)

# The Localize page driven by the simulator and a replayed walk (issue 7), with its screenshots.
add_executable(test_localize_page test_localize_page.cpp)
target_link_libraries(test_localize_page PRIVATE lodestone_gui Qt6::Test lodestone_flags)
target_compile_definitions(test_localize_page PRIVATE
  LODESTONE_SCREENSHOT_DIR="${CMAKE_BINARY_DIR}/screenshots")
add_test(NAME test_localize_page COMMAND test_localize_page)
set_tests_properties(test_localize_page PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen"
                     LABELS Widget TIMEOUT 120)

# The SLAM page on the demo robot and a replayed Kok-Solin walk (issue 6), with its screenshots.
add_executable(test_slam_page test_slam_page.cpp)
target_link_libraries(test_slam_page PRIVATE lodestone_gui Qt6::Test lodestone_flags)
target_compile_definitions(test_slam_page PRIVATE
  LODESTONE_SCREENSHOT_DIR="${CMAKE_BINARY_DIR}/screenshots" LODESTONE_DATASETS="${LODESTONE_DATASETS}")
add_test(NAME test_slam_page COMMAND test_slam_page)
set_tests_properties(test_slam_page PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen"
                     LABELS Widget TIMEOUT 120)

# The Calibration page driven through its buttons by a replayed rotation (issue 4), with screenshots.
add_executable(test_calibration_page test_calibration_page.cpp)
target_link_libraries(test_calibration_page PRIVATE lodestone_gui Qt6::Test lodestone_flags)
target_compile_definitions(test_calibration_page PRIVATE
  LODESTONE_SCREENSHOT_DIR="${CMAKE_BINARY_DIR}/screenshots")
add_test(NAME test_calibration_page COMMAND test_calibration_page)
set_tests_properties(test_calibration_page PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen"
                     LABELS Widget TIMEOUT 120)

# The Sensor page (issue 3): simulator through its URI, charts, statistics, static and interference
# tests, bad sources, a 200 Hz stream measured; screenshots for review.
add_executable(test_sensor_page test_sensor_page.cpp)
target_link_libraries(test_sensor_page PRIVATE lodestone_gui Qt6::Test lodestone_flags)
target_compile_definitions(test_sensor_page PRIVATE
  LODESTONE_SCREENSHOT_DIR="${CMAKE_BINARY_DIR}/screenshots")
add_test(NAME test_sensor_page COMMAND test_sensor_page)
set_tests_properties(test_sensor_page PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen"
                     LABELS Widget TIMEOUT 120)

# The Floor plan page driven by mouse clicks (issue 5): scale, rooms, obstacles, undo, heatmap
# pixels against the legend, difference map, export; screenshots of the floor plan pages.
add_executable(test_floor_plan_page test_floor_plan_page.cpp)
target_link_libraries(test_floor_plan_page PRIVATE lodestone_gui Qt6::Test lodestone_flags)
target_include_directories(test_floor_plan_page PRIVATE ${PROJECT_SOURCE_DIR}/tests/models)
target_compile_definitions(test_floor_plan_page PRIVATE
  LODESTONE_SCREENSHOT_DIR="${CMAKE_BINARY_DIR}/screenshots")
add_test(NAME test_floor_plan_page COMMAND test_floor_plan_page)
set_tests_properties(test_floor_plan_page PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen"
                     LABELS Widget TIMEOUT 120)

# The Survey page: three simulator captures by click, undo, the project file and heatmap checked,
# screenshots mid-capture and after (issue 5).
add_executable(test_survey_page test_survey_page.cpp)
target_link_libraries(test_survey_page PRIVATE lodestone_gui Qt6::Test lodestone_flags)
target_compile_definitions(test_survey_page PRIVATE
  LODESTONE_SCREENSHOT_DIR="${CMAKE_BINARY_DIR}/screenshots")
add_test(NAME test_survey_page COMMAND test_survey_page)
set_tests_properties(test_survey_page PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen"
                     LABELS Widget TIMEOUT 120)

# The Routes and Report pages (issue 7): Table XI, route overlay, Figure 15, report and its exports.
add_executable(test_routes_report_pages test_routes_report_pages.cpp)
target_link_libraries(test_routes_report_pages PRIVATE lodestone_gui Qt6::Test lodestone_flags)
target_compile_definitions(test_routes_report_pages PRIVATE
  LODESTONE_SCREENSHOT_DIR="${CMAKE_BINARY_DIR}/screenshots")
add_test(NAME test_routes_report_pages COMMAND test_routes_report_pages)
set_tests_properties(test_routes_report_pages PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen"
                     LABELS Widget TIMEOUT 120)
