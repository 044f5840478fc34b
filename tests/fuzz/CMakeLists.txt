# libFuzzer targets, one per protocol parser and one per importer (clang only: tests/CMakeLists.txt
# adds this directory when LODESTONE_FUZZ is ON and the compiler is clang). Each runs for a bounded
# time under ctest (label Fuzz); tests/fuzz/run-fuzzers configures a clang build and runs them all.
set(LODESTONE_FUZZ_SECONDS 20 CACHE STRING "Seconds each fuzzer runs under ctest")

# The code under test is compiled again with coverage instrumentation, so the fuzzer sees its
# branches whatever flags lodestone_core was built with. Eigen and the standard library are left
# out of the coverage (coverage_ignorelist.txt): they cost most of the tracing time and their
# branches are not ours. Everything is still built with ASan and UBSan.
set(_fuzz_sanitizers address,undefined)
function(lodestone_fuzz_instrument target)
  target_include_directories(${target} PUBLIC ${PROJECT_SOURCE_DIR}/src/core)
  target_link_libraries(${target} PRIVATE lodestone_flags)
  # Eigen's small-matrix code forced inline: under ASan its evaluators are otherwise out-of-line
  # calls per coefficient, and a 3x3 inverse cost more than parsing the packet it calibrates.
  target_compile_definitions(${target} PUBLIC "EIGEN_STRONG_INLINE=inline __attribute__((always_inline))")
  target_compile_options(${target} PUBLIC -fsanitize=fuzzer-no-link,${_fuzz_sanitizers}
                         -fsanitize-coverage-ignorelist=${CMAKE_CURRENT_SOURCE_DIR}/coverage_ignorelist.txt
                         -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g)
endfunction()

get_property(_protocol_sources GLOBAL PROPERTY LODESTONE_PROTOCOL_SOURCES)
add_library(lodestone_protocols_fuzz STATIC ${_protocol_sources})
target_link_libraries(lodestone_protocols_fuzz PUBLIC Eigen3::Eigen)
lodestone_fuzz_instrument(lodestone_protocols_fuzz)

# The importers (core/io) with the few core sources their data types need; SQLite is the system
# library (not instrumented: the fuzzer steers by our branches, SQLite checks its own input).
get_property(_io_sources GLOBAL PROPERTY LODESTONE_IO_SOURCES)
set(_io_needs field/field_components.cpp field/raw_sample.cpp fingerprint/fingerprint.cpp survey/geometry.cpp
    survey/site.cpp survey/walk.cpp survey/project.cpp gpmap/gp_model.cpp)
list(TRANSFORM _io_needs PREPEND ${PROJECT_SOURCE_DIR}/src/core/)
add_library(lodestone_io_fuzz STATIC ${_io_sources} ${_io_needs})
target_link_libraries(lodestone_io_fuzz PUBLIC Eigen3::Eigen SQLite::SQLite3)
lodestone_fuzz_instrument(lodestone_io_fuzz)

# The targets: protocol parsers, then importers. Inputs are capped at 4096 bytes, except Shimmer3's
# at 1024 (twice its 512-byte buffer: more than five of the largest frames and a buffer refill;
# longer inputs only repeated that at half the speed) and the project file's at 32 KB (a whole
# valid file with 512-byte pages is 17 KB).
set(_protocol_fuzzers motioncal numeric labelled_xyz vectornav shimmer3 thingy52 gatt_values detector calibration_packet)
set(_io_fuzzers fingerprint_csv walk_csv ilc_path ilc_floor raw_log json_reader project_file)
set(_max_len_shimmer3 1024)
set(_max_len_project_file 32768)
add_custom_target(fuzz_all)
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/artifacts)
foreach(name IN LISTS _protocol_fuzzers _io_fuzzers)
  add_executable(fuzz_${name} fuzz_${name}.cpp)
  if(name IN_LIST _io_fuzzers)
    target_link_libraries(fuzz_${name} PRIVATE lodestone_io_fuzz lodestone_flags)
  else()
    target_link_libraries(fuzz_${name} PRIVATE lodestone_protocols_fuzz lodestone_flags)
  endif()
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer,${_fuzz_sanitizers})
  add_dependencies(fuzz_all fuzz_${name})
  set(_max_len 4096)
  if(DEFINED _max_len_${name})
    set(_max_len ${_max_len_${name}})
  endif()
  # Words of the format the mutator would take long to spell (numbers at the edges, keywords).
  set(_dict)
  if(name STREQUAL "project_file")
    set(_dict -dict=${CMAKE_CURRENT_SOURCE_DIR}/project_file.dict)
  elseif(name IN_LIST _io_fuzzers)
    set(_dict -dict=${CMAKE_CURRENT_SOURCE_DIR}/importers.dict)
  endif()
  # New inputs go to the build tree; the seed corpus in the source tree is only read.
  file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/corpus/${name})
  add_test(NAME fuzz_${name}
           COMMAND fuzz_${name} -max_total_time=${LODESTONE_FUZZ_SECONDS} -timeout=5 -rss_limit_mb=2048
                   -max_len=${_max_len} ${_dict} -print_final_stats=1 -artifact_prefix=${CMAKE_CURRENT_BINARY_DIR}/artifacts/${name}-
                   ${CMAKE_CURRENT_BINARY_DIR}/corpus/${name} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  math(EXPR _timeout "${LODESTONE_FUZZ_SECONDS} * 3 + 60")
  set_tests_properties(fuzz_${name} PROPERTIES LABELS Fuzz TIMEOUT ${_timeout})
endforeach()

# Regenerates the project-file seeds (see make_project_seeds.cpp); not part of fuzz_all.
add_executable(make_project_seeds EXCLUDE_FROM_ALL make_project_seeds.cpp)
target_link_libraries(make_project_seeds PRIVATE lodestone_io_fuzz lodestone_flags)
target_link_options(make_project_seeds PRIVATE -fsanitize=fuzzer-no-link,${_fuzz_sanitizers})
