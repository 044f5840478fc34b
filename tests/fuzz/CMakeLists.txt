# libFuzzer targets, one per protocol parser (clang only: tests/CMakeLists.txt adds this directory
# when LODESTONE_FUZZ is ON and the compiler is clang). Each runs for a bounded time under ctest
# (label Fuzz); tests/fuzz/run-fuzzers configures a clang build and runs them all.
set(LODESTONE_FUZZ_SECONDS 20 CACHE STRING "Seconds each fuzzer runs under ctest")

# The parsers are compiled again with coverage instrumentation, so the fuzzer sees their branches
# whatever flags lodestone_core was built with.
set(_fuzz_sanitizers address,undefined)
get_property(_protocol_sources GLOBAL PROPERTY LODESTONE_PROTOCOL_SOURCES)
add_library(lodestone_protocols_fuzz STATIC ${_protocol_sources})
target_include_directories(lodestone_protocols_fuzz PUBLIC ${PROJECT_SOURCE_DIR}/src/core)
target_link_libraries(lodestone_protocols_fuzz PUBLIC Eigen3::Eigen PRIVATE lodestone_flags)
target_compile_options(lodestone_protocols_fuzz PUBLIC -fsanitize=fuzzer-no-link,${_fuzz_sanitizers}
                       -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g)

set(_fuzzers motioncal numeric labelled_xyz vectornav shimmer3 thingy52 gatt_values detector calibration_packet)
add_custom_target(fuzz_all)
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/artifacts)
foreach(name IN LISTS _fuzzers)
  add_executable(fuzz_${name} fuzz_${name}.cpp)
  target_link_libraries(fuzz_${name} PRIVATE lodestone_protocols_fuzz lodestone_flags)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer,${_fuzz_sanitizers})
  add_dependencies(fuzz_all fuzz_${name})
  # New inputs go to the build tree; the seed corpus in the source tree is only read.
  file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/corpus/${name})
  add_test(NAME fuzz_${name}
           COMMAND fuzz_${name} -max_total_time=${LODESTONE_FUZZ_SECONDS} -timeout=5 -rss_limit_mb=2048
                   -max_len=4096 -print_final_stats=1 -artifact_prefix=${CMAKE_CURRENT_BINARY_DIR}/artifacts/${name}-
                   ${CMAKE_CURRENT_BINARY_DIR}/corpus/${name} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  math(EXPR _timeout "${LODESTONE_FUZZ_SECONDS} * 3 + 60")
  set_tests_properties(fuzz_${name} PROPERTIES LABELS Fuzz TIMEOUT ${_timeout})
endforeach()
