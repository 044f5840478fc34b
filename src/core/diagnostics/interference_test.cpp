// InterferenceTest: baseline, then a thresholded smoothed deviation with hysteresis.
#include "diagnostics/interference_test.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "io/json_writer.h"

namespace lodestone::diagnostics {

std::string validate(const InterferenceParams& p) {
  if (p.baseline_samples < 2) return "the baseline needs at least 2 samples";
  if (!(p.threshold_ut > 0.0) || !std::isfinite(p.threshold_ut)) return "the threshold must be a positive number of uT";
  if (!(p.hysteresis_ut >= 0.0) || p.hysteresis_ut >= p.threshold_ut)
    return "the hysteresis must be at least 0 and smaller than the threshold";
  if (p.smoothing_samples < 1) return "the moving average needs at least 1 sample";
  if (p.confirm_samples < 1) return "an event needs at least 1 confirming sample";
  return {};
}

std::string_view interference_phase_key(InterferencePhase p) {
  switch (p) {
    case InterferencePhase::Baseline: return "baseline";
    case InterferencePhase::Clear: return "clear";
    case InterferencePhase::Interfered: return "interfered";
  }
  return "baseline";
}

double InterferenceReport::first_interference_s() const {
  return events.empty() ? -1.0 : events.front().start_t - monitor_start_t;
}

InterferenceTest::InterferenceTest(const InterferenceParams& params) : baseline_(params.baseline_samples) {
  if (const std::string why = validate(params); !why.empty()) throw std::invalid_argument(why);
  report_.params = params;
}

void InterferenceTest::reset() {
  const InterferenceParams p = report_.params;
  report_ = InterferenceReport{};
  report_.params = p;
  baseline_.reset();
  window_.clear();
  window_sum_ = Vec3::Zero();
  baseline_f_ = 0.0;
  run_ = 0;
}

double InterferenceTest::baselineProgress() const {
  return report_.phase == InterferencePhase::Baseline ? baseline_.progress() : 1.0;
}

bool InterferenceTest::add(const RawSample& sample) {
  if (!sample.mag.allFinite()) {
    ++report_.rejected;
    return false;
  }
  ++report_.samples;
  report_.last_t = sample.t;
  const InterferencePhase before = report_.phase;
  if (report_.phase == InterferencePhase::Baseline) {
    baseline_.add(sample);
    if (baseline_.complete()) finish_baseline();
    return report_.phase != before;
  }
  window_.push_back(sample.mag);
  window_sum_ += sample.mag;
  if (window_.size() > report_.params.smoothing_samples) {
    window_sum_ -= window_.front();
    window_.pop_front();
  }
  const Vec3 smoothed = window_sum_ / static_cast<double>(window_.size());
  monitor(sample, smoothed, smoothed.norm());
  return report_.phase != before;
}

void InterferenceTest::finish_baseline() {
  report_.baseline = baseline_.result();
  report_.baseline_mag_ut = Vec3(report_.baseline[Component::Xs].mean_ut, report_.baseline[Component::Ys].mean_ut,
                                 report_.baseline[Component::Zs].mean_ut);
  // F of the mean vector, so that the smoothed F (the norm of the smoothed vector) compares like with like.
  baseline_f_ = report_.baseline_mag_ut.norm();
  report_.phase = InterferencePhase::Clear;
  report_.monitor_start_t = std::numeric_limits<double>::quiet_NaN();  // set by the first monitored reading
}

void InterferenceTest::monitor(const RawSample& sample, const Vec3& smoothed, double smoothed_f) {
  InterferenceReport& r = report_;
  const InterferenceParams& p = r.params;
  if (std::isnan(r.monitor_start_t)) r.monitor_start_t = sample.t;
  const Vec3 delta = smoothed - r.baseline_mag_ut;
  const double delta_f = smoothed_f - baseline_f_;
  const double dev = p.measure == InterferenceMeasure::Vector ? delta.norm() : std::abs(delta_f);
  r.deviation_ut = dev;
  r.max_deviation_ut = std::max(r.max_deviation_ut, dev);

  if (r.phase == InterferencePhase::Clear) {
    if (dev >= p.threshold_ut) {
      // The confirming readings belong to the event: their peak counts too.
      if (run_++ == 0 || dev > run_peak_.peak_deviation_ut) {
        if (run_ == 1) run_start_t_ = sample.t;
        run_peak_.peak_deviation_ut = dev;
        run_peak_.peak_t = sample.t;
        run_peak_.peak_delta_ut = delta;
        run_peak_.peak_delta_f_ut = delta_f;
      }
    } else {
      run_ = 0;
    }
    if (run_ >= p.confirm_samples) {
      InterferenceEvent e = run_peak_;
      e.start_t = run_start_t_;
      e.end_t = sample.t;
      e.open = true;
      r.events.push_back(e);
      r.phase = InterferencePhase::Interfered;
      run_ = 0;
    }
  } else {
    if (dev < p.threshold_ut - p.hysteresis_ut) {
      if (run_++ == 0) run_start_t_ = sample.t;
    } else {
      run_ = 0;
    }
  }
  if (r.phase == InterferencePhase::Interfered) {
    InterferenceEvent& e = r.events.back();
    e.end_t = sample.t;
    if (dev > e.peak_deviation_ut) {
      e.peak_deviation_ut = dev;
      e.peak_t = sample.t;
      e.peak_delta_ut = delta;
      e.peak_delta_f_ut = delta_f;
    }
    if (run_ >= p.confirm_samples) {
      e.end_t = run_start_t_;
      e.open = false;
      r.phase = InterferencePhase::Clear;
      run_ = 0;
    }
  }
}

double interference_range_cm(double approach_speed_cm_s, double interference_start_s, double contact_s) {
  if (!(approach_speed_cm_s > 0.0) || !(contact_s >= interference_start_s))
    return std::numeric_limits<double>::quiet_NaN();
  return approach_speed_cm_s * (contact_s - interference_start_s);
}

std::string interference_report_to_json(const InterferenceReport& r, int indent) {
  JsonWriter w(indent);
  const InterferenceParams& p = r.params;
  w.begin_object();
  w.key("format").value("lodestone-interference-test").key("version").value(1);
  w.key("params").begin_object();
  w.key("baseline_samples").value(p.baseline_samples).key("threshold_ut").value(p.threshold_ut);
  w.key("hysteresis_ut").value(p.hysteresis_ut).key("smoothing_samples").value(p.smoothing_samples);
  w.key("confirm_samples").value(p.confirm_samples);
  w.key("measure").value(p.measure == InterferenceMeasure::Vector ? "vector" : "total");
  w.end_object();
  w.key("phase").value(interference_phase_key(r.phase));
  w.key("samples").value(r.samples).key("rejected").value(r.rejected);
  w.key("baseline").begin_object();
  w.key("samples").value(r.baseline.samples);
  w.key("mean_ut").begin_array();
  for (int i = 0; i < 3; ++i) w.value(r.baseline_mag_ut[i]);
  w.end_array();
  w.key("sd_ut").begin_array();
  for (Component c : {Component::Xs, Component::Ys, Component::Zs}) w.value(r.baseline[c].sd_ut);
  w.end_array();
  w.key("f_mean_ut").value(r.baseline[Component::F].mean_ut).key("f_sd_ut").value(r.baseline[Component::F].sd_ut);
  w.end_object();
  const bool monitoring = r.phase != InterferencePhase::Baseline && std::isfinite(r.monitor_start_t);
  w.key("monitor_start_t_s");
  if (monitoring) w.value(r.monitor_start_t);
  else w.null();
  w.key("deviation_ut").value(r.deviation_ut).key("max_deviation_ut").value(r.max_deviation_ut);
  w.key("first_interference_s");
  if (r.events.empty()) w.null();
  else w.value(r.first_interference_s());
  w.key("events").begin_array();
  for (const InterferenceEvent& e : r.events) {
    w.begin_object();
    w.key("start_t_s").value(e.start_t).key("end_t_s").value(e.end_t).key("open").value(e.open);
    w.key("start_s").value(e.start_t - r.monitor_start_t).key("duration_s").value(e.duration_s());
    w.key("peak_deviation_ut").value(e.peak_deviation_ut).key("peak_t_s").value(e.peak_t);
    w.key("peak_delta_ut").begin_array();
    for (int i = 0; i < 3; ++i) w.value(e.peak_delta_ut[i]);
    w.end_array();
    w.key("peak_delta_f_ut").value(e.peak_delta_f_ut);
    w.end_object();
  }
  w.end_array();
  w.end_object();
  return w.str();
}

}  // namespace lodestone::diagnostics
