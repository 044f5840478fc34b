# Test suites mirror src/: core (GoogleTest), models and app (QtTest, offscreen), cli.
find_package(GTest REQUIRED)
include(GoogleTest)

# Where tests find the real datasets (../shared/datasets from the project root).
get_filename_component(LODESTONE_DATASETS "${PROJECT_SOURCE_DIR}/../shared/datasets" ABSOLUTE)

# lodestone_gtest(NAME SOURCES...) : a GoogleTest program linked to the core, its tests registered.
function(lodestone_gtest name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE lodestone_core lodestone_flags GTest::gtest GTest::gtest_main)
  set_target_properties(${name} PROPERTIES AUTOMOC OFF AUTOUIC OFF AUTORCC OFF)  # no Qt here
  target_compile_definitions(${name} PRIVATE LODESTONE_DATASETS="${LODESTONE_DATASETS}"
                             LODESTONE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS Unit)
endfunction()

add_subdirectory(core)
if(LODESTONE_BUILD_GUI)
  if(LODESTONE_BUILD_APP)
    add_subdirectory(models)
    add_subdirectory(sensors)
    add_subdirectory(app)
    add_subdirectory(packaging)
    add_subdirectory(translations)
  endif()
  add_subdirectory(cli)
  add_subdirectory(docs)  # docs/cli pages against lodestone-cli --help, their examples run
endif()
if(LODESTONE_FUZZ AND CMAKE_CXX_COMPILER_ID MATCHES "Clang")  # libFuzzer targets: tests/fuzz/run-fuzzers
  add_subdirectory(fuzz)
endif()
