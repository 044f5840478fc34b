// The paper's static test (Sec. II-A, Tables I, III, IV, V): the sensor lies still, N samples are
// taken, and each component X', Y', Z', F, H' (and Z, H when gravity is known) is summarised by its
// mean and standard deviation. Fed sample by sample; two results compare as in Table V.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

#include "diagnostics/running_stats.h"
#include "field/field_components.h"
#include "field/raw_sample.h"

namespace lodestone::diagnostics {

struct ComponentSummary {
  std::uint64_t n = 0;  // finite values seen (Z and H need an accelerometer or orientation)
  double mean_ut = 0.0;
  double sd_ut = 0.0;   // sample standard deviation (n - 1); NaN for n < 2
  double min_ut = 0.0;
  double max_ut = 0.0;
  bool valid() const { return n > 0; }
};

struct StaticTestResult {
  std::string label;       // what the surveyor called the run ("Shimmer, desk, no hand contact")
  std::string source_id;   // SampleSource::id() of the device ("serial:/dev/ttyACM0")
  std::string created_utc; // ISO 8601 time the run finished, as given by the caller
  std::uint64_t samples = 0;   // samples summarised
  std::uint64_t rejected = 0;  // samples skipped: a non-finite magnetometer reading
  double t_first = 0.0;        // sample times (s) of the first and last summarised samples
  double t_last = 0.0;
  std::optional<std::uint64_t> parse_errors;  // the source's parser rejects during the run, when known
  std::array<ComponentSummary, kComponentCount> components{};

  const ComponentSummary& operator[](Component c) const { return components[static_cast<int>(c)]; }
  double duration_s() const { return samples > 1 ? t_last - t_first : 0.0; }
  // Mean sample rate from the sample times; 0 when it cannot be told (fewer than 2 samples).
  double rate_hz() const;
};

class StaticTest {
 public:
  // target_samples: the N of the test (the paper takes 200); 0 means no limit (stop by hand).
  explicit StaticTest(std::size_t target_samples = 200) : target_(target_samples) {}

  // Adds one reading; ignored once complete(). Returns whether it was used.
  bool add(const RawSample& sample);
  void reset();

  std::size_t target() const { return target_; }
  std::uint64_t count() const { return used_; }
  bool complete() const { return target_ > 0 && used_ >= target_; }
  double progress() const;  // 0..1 of the target; 0 without a target

  // The summary of what has been added so far (label, source and time left for the caller).
  StaticTestResult result() const;

 private:
  std::size_t target_;
  std::uint64_t used_ = 0;
  std::uint64_t rejected_ = 0;
  double t_first_ = 0.0;
  double t_last_ = 0.0;
  std::array<RunningStats, kComponentCount> stats_{};
};

}  // namespace lodestone::diagnostics
