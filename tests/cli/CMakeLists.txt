# End-to-end tests of lodestone-cli: the binary is run as a user would, its files and JSON checked.
add_executable(test_cli test_cli.cpp)
target_link_libraries(test_cli PRIVATE lodestone_core lodestone_flags GTest::gtest GTest::gtest_main)
target_compile_definitions(test_cli PRIVATE LODESTONE_CLI="$<TARGET_FILE:lodestone-cli>"
                           LODESTONE_DATASETS="${LODESTONE_DATASETS}")
set_target_properties(test_cli PROPERTIES AUTOMOC OFF AUTOUIC OFF AUTORCC OFF)
add_dependencies(test_cli lodestone-cli)
gtest_discover_tests(test_cli DISCOVERY_TIMEOUT 60 PROPERTIES LABELS Cli TIMEOUT 300
                     ENVIRONMENT "QT_QPA_PLATFORM=offscreen")

# The GP-map verbs: survey-plan, changes, export --grid gp (on the demo and a real walk).
add_executable(test_cli_gpmap test_cli_gpmap.cpp)
target_link_libraries(test_cli_gpmap PRIVATE lodestone_core lodestone_flags GTest::gtest GTest::gtest_main)
target_compile_definitions(test_cli_gpmap PRIVATE LODESTONE_CLI="$<TARGET_FILE:lodestone-cli>"
                           LODESTONE_DATASETS="${LODESTONE_DATASETS}")
set_target_properties(test_cli_gpmap PROPERTIES AUTOMOC OFF AUTOUIC OFF AUTORCC OFF)
add_dependencies(test_cli_gpmap lodestone-cli)
gtest_discover_tests(test_cli_gpmap DISCOVERY_TIMEOUT 60 PROPERTIES LABELS Cli TIMEOUT 300
                     ENVIRONMENT "QT_QPA_PLATFORM=offscreen")

# The live-source verbs (record, sensor-test): only with the sensors library.
if(TARGET lodestone_sensors)
  add_executable(test_cli_sensors test_cli_sensors.cpp)
  target_link_libraries(test_cli_sensors PRIVATE lodestone_core lodestone_flags GTest::gtest GTest::gtest_main)
  target_compile_definitions(test_cli_sensors PRIVATE LODESTONE_CLI="$<TARGET_FILE:lodestone-cli>")
  set_target_properties(test_cli_sensors PROPERTIES AUTOMOC OFF AUTOUIC OFF AUTORCC OFF)
  add_dependencies(test_cli_sensors lodestone-cli)
  gtest_discover_tests(test_cli_sensors DISCOVERY_TIMEOUT 60 PROPERTIES LABELS Cli TIMEOUT 120)
endif()

# `report`: the PDF's text against evaluate/localize --json (needs pdftotext; skipped without it).
add_executable(test_cli_report test_cli_report.cpp)
target_link_libraries(test_cli_report PRIVATE lodestone_core lodestone_flags GTest::gtest GTest::gtest_main)
target_compile_definitions(test_cli_report PRIVATE LODESTONE_CLI="$<TARGET_FILE:lodestone-cli>")
set_target_properties(test_cli_report PROPERTIES AUTOMOC OFF AUTOUIC OFF AUTORCC OFF)
add_dependencies(test_cli_report lodestone-cli)
gtest_discover_tests(test_cli_report DISCOVERY_TIMEOUT 60 PROPERTIES LABELS Cli TIMEOUT 300
                     ENVIRONMENT "QT_QPA_PLATFORM=offscreen")

# Map images: site names in Chinese and Arabic have glyphs; heatmap text grows with --width.
if(TARGET Qt6::Gui)
add_executable(test_cli_images test_cli_images.cpp)
target_link_libraries(test_cli_images PRIVATE Qt6::Gui lodestone_flags GTest::gtest GTest::gtest_main)
target_compile_definitions(test_cli_images PRIVATE LODESTONE_CLI="$<TARGET_FILE:lodestone-cli>")
set_target_properties(test_cli_images PROPERTIES AUTOMOC OFF AUTOUIC OFF AUTORCC OFF)
add_dependencies(test_cli_images lodestone-cli)
gtest_discover_tests(test_cli_images DISCOVERY_TIMEOUT 60 PROPERTIES LABELS Cli TIMEOUT 300
                     ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
endif()

# GIS exports read by GDAL's ogrinfo/ogr2ogr (skipped without gdal-bin), and reading a held project.
add_executable(test_cli_gis test_cli_gis.cpp)
target_link_libraries(test_cli_gis PRIVATE lodestone_core lodestone_flags GTest::gtest GTest::gtest_main)
target_compile_definitions(test_cli_gis PRIVATE LODESTONE_CLI="$<TARGET_FILE:lodestone-cli>")
set_target_properties(test_cli_gis PROPERTIES AUTOMOC OFF AUTOUIC OFF AUTORCC OFF)
add_dependencies(test_cli_gis lodestone-cli)
gtest_discover_tests(test_cli_gis DISCOVERY_TIMEOUT 60 PROPERTIES LABELS Cli TIMEOUT 300
                     ENVIRONMENT "QT_QPA_PLATFORM=offscreen")

# `track`: the particle filter on the real Kok-Solin walks, the JSON contract and the failures.
add_executable(test_cli_track test_cli_track.cpp)
target_link_libraries(test_cli_track PRIVATE lodestone_core lodestone_flags GTest::gtest GTest::gtest_main)
target_compile_definitions(test_cli_track PRIVATE LODESTONE_CLI="$<TARGET_FILE:lodestone-cli>"
                           LODESTONE_DATASETS="${LODESTONE_DATASETS}")
set_target_properties(test_cli_track PROPERTIES AUTOMOC OFF AUTOUIC OFF AUTORCC OFF)
add_dependencies(test_cli_track lodestone-cli)
gtest_discover_tests(test_cli_track DISCOVERY_TIMEOUT 60 PROPERTIES LABELS Cli TIMEOUT 600)
