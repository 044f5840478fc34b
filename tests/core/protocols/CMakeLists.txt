# Tests of core/protocols: every parser on recorded-style byte strings, split at every boundary,
# with garbage, overlong lines, NaN/inf, absurd values and bad checksums (owned with src/core/protocols).
lodestone_gtest(test_core_protocols
  test_text_basics.cpp
  test_motioncal_parser.cpp
  test_motioncal_calibration_packet.cpp
  test_numeric_and_labelled.cpp
  test_vectornav_parser.cpp
  test_shimmer3.cpp
  test_ble_decoders.cpp
  test_protocol_detector.cpp
  test_line_protocol_trials.cpp
)
