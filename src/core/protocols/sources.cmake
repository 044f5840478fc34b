# Sources of core/protocols: byte-stream parsers for the sensor protocols (no I/O, fuzzed).
# The list is also published as a global property so tests/fuzz can build an instrumented copy.
set(_lodestone_protocol_sources
  parse_stats.cpp
  mag_scale.cpp
  plausibility_limits.cpp
  number_scan.cpp
  line_parser.cpp
  checksums.cpp
  motioncal_parser.cpp
  motioncal_calibration_packet.cpp
  numeric_line_parser.cpp
  labelled_xyz_parser.cpp
  vectornav_parser.cpp
  device_clock.cpp
  shimmer3_commands.cpp
  shimmer3_calibration.cpp
  shimmer3_parser.cpp
  thingy52_decoder.cpp
  gatt_values_decoder.cpp
  protocol_registry.cpp
  line_protocol_trials.cpp
  protocol_detector.cpp
)
set(_lodestone_protocol_relative ${_lodestone_protocol_sources})
list(TRANSFORM _lodestone_protocol_relative PREPEND protocols/)
target_sources(lodestone_core PRIVATE ${_lodestone_protocol_relative})
list(TRANSFORM _lodestone_protocol_sources PREPEND ${CMAKE_CURRENT_LIST_DIR}/)
set_property(GLOBAL PROPERTY LODESTONE_PROTOCOL_SOURCES ${_lodestone_protocol_sources})
