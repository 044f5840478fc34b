// The paper's interference test (Sec. II-A, Table VI): with the sensor still, a baseline of the
// field is taken; then an object is brought near and the test reports when, and how far, the field
// departs from the baseline. The deviation is that of a short moving average (so sensor noise of
// 0.5 uT does not trip it); an event starts after `confirm_samples` readings at or above the
// threshold and ends after as many below threshold - hysteresis, so a reading near the threshold
// does not flicker between states.
#pragma once

#include <cstddef>
#include <cstdint>
#include <deque>
#include <string>
#include <string_view>
#include <vector>

#include "diagnostics/static_test.h"
#include "field/raw_sample.h"

namespace lodestone::diagnostics {

enum class InterferenceMeasure {
  Vector,  // |B - B0|: catches a change of direction that leaves F unchanged
  Total,   // |F - F0|: the total intensity only, as the paper's Figure 6 plots
};

struct InterferenceParams {
  std::size_t baseline_samples = 100;  // half a second at 200 Hz, 10 s at 10 Hz
  double threshold_ut = 2.0;           // four times the paper's sensor noise (Table III: ~0.5 uT)
  double hysteresis_ut = 0.5;          // an event ends below threshold - hysteresis
  std::size_t smoothing_samples = 5;   // moving average length before the deviation is taken
  std::size_t confirm_samples = 3;     // consecutive readings needed to enter or leave an event
  InterferenceMeasure measure = InterferenceMeasure::Vector;
};
// Empty when valid, else what is wrong ("the hysteresis must be smaller than the threshold").
std::string validate(const InterferenceParams& p);

enum class InterferencePhase { Baseline, Clear, Interfered };
std::string_view interference_phase_key(InterferencePhase p);  // "baseline", "clear", "interfered"

struct InterferenceEvent {
  double start_t = 0.0;   // sample time of the first reading of the confirming run
  double end_t = 0.0;     // sample time the field was back (first reading of the calm run); open: last seen
  bool open = true;       // still interfered
  double peak_deviation_ut = 0.0;
  double peak_t = 0.0;
  Vec3 peak_delta_ut = Vec3::Zero();  // smoothed X', Y', Z' minus baseline at the peak
  double peak_delta_f_ut = 0.0;       // smoothed F minus baseline F at the peak
  double duration_s() const { return end_t - start_t; }
};

struct InterferenceReport {
  InterferenceParams params;
  InterferencePhase phase = InterferencePhase::Baseline;
  std::uint64_t samples = 0;   // readings used (baseline included)
  std::uint64_t rejected = 0;  // non-finite readings skipped
  StaticTestResult baseline;   // mean and sd of the baseline readings
  Vec3 baseline_mag_ut = Vec3::Zero();
  double monitor_start_t = 0.0;  // sample time of the first reading after the baseline
  double last_t = 0.0;
  double deviation_ut = 0.0;      // current smoothed deviation
  double max_deviation_ut = 0.0;  // since the baseline
  std::vector<InterferenceEvent> events;
  // Seconds from the end of the baseline to the first event (Table VI "start of interference");
  // negative when there has been none.
  double first_interference_s() const;
};

class InterferenceTest {
 public:
  // Throws std::invalid_argument when validate(params) is not empty.
  explicit InterferenceTest(const InterferenceParams& params = {});

  // Adds one reading. Returns true when the phase changed with it.
  bool add(const RawSample& sample);
  // Starts over with a new baseline (same parameters).
  void reset();

  InterferencePhase phase() const { return report_.phase; }
  const InterferenceReport& report() const { return report_; }
  double baselineProgress() const;  // 0..1 while the baseline is taken

 private:
  void finish_baseline();
  void monitor(const RawSample& sample, const Vec3& smoothed, double smoothed_f);

  InterferenceReport report_;
  StaticTest baseline_;
  std::deque<Vec3> window_;  // last smoothing_samples magnetometer readings
  Vec3 window_sum_ = Vec3::Zero();
  double baseline_f_ = 0.0;
  std::size_t run_ = 0;        // consecutive readings on the other side of the entry/exit level
  double run_start_t_ = 0.0;
  InterferenceEvent run_peak_;  // the peak of the readings confirming an event
};

// Table VI's "interference range": an object approaching at a constant speed reaches the sensor
// at contact_s; where it was when the interference started is speed x (contact_s - start_s).
// NaN when the speed is not positive or the contact precedes the start.
double interference_range_cm(double approach_speed_cm_s, double interference_start_s, double contact_s);

// The report as JSON (parameters, baseline, events, times relative to the monitoring start too).
std::string interference_report_to_json(const InterferenceReport& r, int indent = 2);

}  // namespace lodestone::diagnostics
