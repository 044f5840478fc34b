// Running a live source from the command line (record, sensor-test): the URI is parsed and the
// source built, a QCoreApplication event loop runs until enough samples or seconds, the source
// ends (a replay), an error, Ctrl-C, or a timeout with no samples at all, each with a clear message.
#pragma once

#include <cstdint>
#include <functional>
#include <string>

#include "sample_source.h"

namespace lodestone::cli {

struct SourceRunOptions {
  std::string uri;
  double seconds = 0.0;          // stop after this long (0: no limit)
  std::uint64_t samples = 0;     // stop after this many samples (0: no limit)
  double timeout_s = 10.0;       // fail when no sample arrived within this long
  bool progress = true;          // a status line on stderr each second
};

struct SourceRunResult {
  std::uint64_t samples = 0;
  double elapsed_s = 0.0;
  bool interrupted = false;      // Ctrl-C
  bool source_ended = false;     // a replay reached its end
  sensors::SourceStatistics stats;
  std::string source_id;
};

// `setup` gets the built source before it starts (connect a recorder there; return false with
// `error` set to abort); `on_sample` sees every sample. Throws UsageError for a bad URI and
// std::runtime_error for a source that cannot be built or fails, or the no-sample timeout.
SourceRunResult run_source(const SourceRunOptions& options,
                           const std::function<bool(sensors::SampleSource&, std::string& error)>& setup,
                           const std::function<void(const RawSample&)>& on_sample);

// Parse-error counters as "checksum 2, bad_number 1" ("none" when clean).
std::string parse_error_summary(const sensors::SourceStatistics& stats);

}  // namespace lodestone::cli
