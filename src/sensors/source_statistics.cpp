// SampleCounter: the rate over a sliding two-second window of arrival times, and gap detection on
// the sample clock (so host scheduling jitter from batched serial reads is not mistaken for loss).
#include "source_statistics.h"

#include <cmath>

namespace lodestone::sensors {

namespace {
constexpr double kRateWindowS = 2.0;
constexpr double kGapFactor = 2.5;    // an interval this many typical periods long is a gap
constexpr double kPeriodWeight = 0.05;
}  // namespace

void SampleCounter::onSample(double host_t, double sample_t) {
  if (samples_ > 0) {
    const double dt = sample_t - last_sample_t_;
    if (period_ > 0.0 && dt > kGapFactor * period_) {
      ++gaps_;
      dropped_ += static_cast<std::uint64_t>(std::llround(dt / period_)) - 1;
    } else if (dt > 0.0) {
      period_ = period_ > 0.0 ? (1.0 - kPeriodWeight) * period_ + kPeriodWeight * dt : dt;
    }
  }
  ++samples_;
  last_sample_t_ = sample_t;
  last_host_ = host_t;
  arrivals_.push_back(host_t);
  while (!arrivals_.empty() && arrivals_.front() < host_t - kRateWindowS) arrivals_.pop_front();
}

void SampleCounter::fill(SourceStatistics& s, double host_now) const {
  s.samples = samples_;
  s.gaps = gaps_;
  s.dropped = dropped_;
  s.last_sample_t = samples_ > 0 ? last_sample_t_ : -1.0;
  s.last_sample_age_s = samples_ > 0 ? host_now - last_host_ : -1.0;
  // Rate from the samples in the window ending now; stale arrivals count as idle.
  std::size_t n = 0;
  double first = 0.0;
  for (double a : arrivals_) {
    if (a < host_now - kRateWindowS) continue;
    if (n == 0) first = a;
    ++n;
  }
  if (n >= 2 && last_host_ > first) s.rate_hz = static_cast<double>(n - 1) / (last_host_ - first);
  else s.rate_hz = 0.0;
}

}  // namespace lodestone::sensors
