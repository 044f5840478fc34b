# Tests of core/diagnostics (the static and interference tests of the paper's Sec. II-A) and of
# the core's sample ring.
lodestone_gtest(test_core_diagnostics
  test_sample_ring.cpp
  test_static_test.cpp
  test_static_json.cpp
  test_interference_test.cpp
)
