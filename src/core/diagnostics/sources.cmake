# Sources of core/diagnostics: the paper's sensor tests (Sec. II-A), static and interference.
target_sources(lodestone_core PRIVATE
  diagnostics/static_test.cpp
  diagnostics/static_comparison.cpp
  diagnostics/static_test_json.cpp
  diagnostics/interference_test.cpp
)
