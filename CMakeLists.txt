# Lodestone: geomagnetic indoor surveying, localization and SLAM (GPL-3.0-or-later).
cmake_minimum_required(VERSION 3.25)
project(Lodestone VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Geomagnetic indoor surveying, localization and SLAM")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(LODESTONE_WERROR "Treat warnings as errors (CI turns this on)" OFF)
option(LODESTONE_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
option(LODESTONE_BUILD_GUI "Build everything that needs Qt (the CLI renders images with Qt Gui)" ON)
option(LODESTONE_BUILD_APP "Build the sensors, models and the GUI application" ON)
option(LODESTONE_BUILD_BENCH "Build Google Benchmark programs" ON)
option(LODESTONE_FUZZ "Build the libFuzzer targets of tests/fuzz (clang only; tests/fuzz/run-fuzzers)" OFF)

include(cmake/Warnings.cmake)
include(GNUInstallDirs)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(SQLite3 REQUIRED)

# Where the installed program finds its demo site and translations.
set(LODESTONE_DATA_DIR "${CMAKE_INSTALL_FULL_DATADIR}/lodestone")

enable_testing()
add_subdirectory(src/core)
if(LODESTONE_BUILD_GUI)
  find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Widgets Charts SerialPort Bluetooth Test)
  set(CMAKE_AUTOMOC ON)
  set(CMAKE_AUTOUIC ON)
  set(CMAKE_AUTORCC ON)
  add_subdirectory(src/report)  # Qt Gui rendering of the evaluation report, for the CLI and the GUI
  if(LODESTONE_BUILD_APP)
    add_subdirectory(src/sensors)
    add_subdirectory(src/models)
    add_subdirectory(src/app)
    add_subdirectory(translations)
  endif()
  add_subdirectory(src/cli)
  add_subdirectory(resources)
endif()
add_subdirectory(tests)
if(LODESTONE_BUILD_BENCH)
  add_subdirectory(bench)
endif()
add_subdirectory(packaging)
