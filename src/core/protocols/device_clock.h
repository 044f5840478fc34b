// Turns a wrapping device tick counter (Shimmer3: 16 or 24 bits at 32768 Hz) into host-clock
// seconds: unwrapped, anchored to the host time of the first packet, and re-anchored after a reset.
#pragma once

#include <cstdint>

namespace lodestone {

class DeviceClock {
 public:
  // A device more than this far from the host clock has been reset (or has drifted for hours).
  static constexpr double kMaxOffsetSeconds = 2.0;

  DeviceClock(int counter_bits, double ticks_per_second);

  // Seconds on the host clock for a packet stamped `ticks` that arrived at `host_t`. Wraps are
  // counted from successive ticks; when the host clock says a gap lasted longer than a counter
  // period, the wraps the modular difference cannot show are added back.
  double to_host_seconds(std::uint32_t ticks, double host_t);
  void reset() { started_ = false; }

  std::uint64_t unwrapped_ticks() const { return total_; }

 private:
  std::uint64_t modulus_;
  double hz_;
  bool started_ = false;
  std::uint32_t last_ = 0;
  std::uint64_t total_ = 0;
  double anchor_host_ = 0.0;  // host time of tick total_ = 0
  double last_host_ = 0.0;
};

}  // namespace lodestone
