// Per-source statistics a surveyor reads on the Sensor page and in `sensor-test`: how many samples,
// at what rate, what the parser rejected and why, how many readings went missing, and when the last
// sample arrived. SampleSource keeps the sample counters for every source; parsing sources add
// their ParseStats.
#pragma once

#include <cstdint>
#include <deque>

#include <QMetaType>
#include <QString>

#include "protocols/parse_stats.h"

namespace lodestone::sensors {

struct SourceStatistics {
  std::uint64_t samples = 0;        // samples emitted since the source was created
  double rate_hz = 0.0;             // over the last ~2 s of host time; 0 when idle
  lodestone::ParseStats parse;      // parser counters by reason (all zero for sources without one)
  std::uint64_t bytes = 0;          // bytes received from the device (byte transports)
  std::uint64_t gaps = 0;           // intervals between samples longer than 2.5 typical periods
  std::uint64_t dropped = 0;        // readings estimated missing in those gaps
  std::uint64_t undetected_bytes = 0;  // bytes in which auto-detection recognised no protocol
  std::uint64_t reconnects = 0;     // successful reconnections after a disconnect
  double last_sample_t = -1.0;      // sample time (s) of the last sample; negative before the first
  double last_sample_age_s = -1.0;  // host seconds since the last sample arrived; negative before
  QString protocol;                 // protocol key in use ("motioncal"); empty while detecting or n/a

  std::uint64_t parse_errors() const { return parse.total_rejected(); }
};

// Keeps the sample-side counters from arrival times (host seconds) and sample times. Gaps are
// judged on sample times against a slowly adapting typical period, so a device that pauses or a
// serial buffer that overflowed shows up as gaps with an estimate of the readings lost.
class SampleCounter {
 public:
  void onSample(double host_t, double sample_t);
  // Fills samples, rate_hz, gaps, dropped, last_sample_t and last_sample_age_s as of host time now.
  void fill(SourceStatistics& s, double host_now) const;

 private:
  std::uint64_t samples_ = 0;
  std::deque<double> arrivals_;  // host times within the rate window
  double last_host_ = -1.0;
  double last_sample_t_ = 0.0;
  double period_ = 0.0;          // typical interval between sample times (EWMA of normal intervals)
  std::uint64_t gaps_ = 0;
  std::uint64_t dropped_ = 0;
};

}  // namespace lodestone::sensors

Q_DECLARE_METATYPE(lodestone::sensors::SourceStatistics)
