// A static test result as JSON, to save a run and compare it later with another run or sensor.
// The object also carries the flat keys of `lodestone-cli sensor-test --json` (samples, rate_hz,
// mean_ut and sd_ut for X', Y', Z', f_mean_ut, f_sd_ut, parse_errors), so one format serves both.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

#include "diagnostics/static_test.h"

namespace lodestone::diagnostics {

inline constexpr std::string_view kStaticTestFormat = "lodestone-static-test";
inline constexpr int kStaticTestVersion = 1;

// indent 0: one line; > 0: pretty-printed.
std::string static_test_to_json(const StaticTestResult& r, int indent = 2);
// Throws IoError BadFormat naming `source` when the text is not JSON, not a static test, written by
// a newer version (IoError NewerVersion), or a value is missing or of the wrong type.
StaticTestResult static_test_from_json(std::string_view text, std::string_view source);

// Files: crash-safe write (temp file + rename); read errors are IoError naming the file.
void save_static_test(const std::filesystem::path& path, const StaticTestResult& r);
StaticTestResult load_static_test(const std::filesystem::path& path);

}  // namespace lodestone::diagnostics
