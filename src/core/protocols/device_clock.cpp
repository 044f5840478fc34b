// Device tick unwrapping. The host time only corrects whole missed periods; the tick counter
// gives the fine timing, which is why samples keep their device spacing despite bursty delivery.
#include "protocols/device_clock.h"

#include <cmath>

namespace lodestone {

DeviceClock::DeviceClock(int counter_bits, double ticks_per_second)
    : modulus_(std::uint64_t{1} << (counter_bits < 1 ? 1 : counter_bits > 32 ? 32 : counter_bits)),
      hz_(ticks_per_second > 0.0 ? ticks_per_second : 1.0) {}

double DeviceClock::to_host_seconds(std::uint32_t ticks, double host_t) {
  ticks = static_cast<std::uint32_t>(ticks & (modulus_ - 1));
  if (!started_) {
    started_ = true;
    last_ = ticks;
    total_ = 0;
    anchor_host_ = host_t;
    last_host_ = host_t;
    return host_t;
  }
  std::uint64_t delta = (static_cast<std::uint64_t>(ticks) + modulus_ - last_) & (modulus_ - 1);
  const double host_dt = host_t - last_host_;
  if (std::isfinite(host_dt) && host_dt > 0.0) {
    const double missed = std::round((host_dt * hz_ - static_cast<double>(delta)) / static_cast<double>(modulus_));
    // Bounded so a host clock jump cannot push the counter to overflow.
    if (missed > 0.0 && missed < 1e6) delta += static_cast<std::uint64_t>(missed) * modulus_;
  }
  total_ += delta;
  last_ = ticks;
  last_host_ = host_t;
  double t = anchor_host_ + static_cast<double>(total_) / hz_;
  if (std::abs(t - host_t) > kMaxOffsetSeconds) {
    anchor_host_ = host_t - static_cast<double>(total_) / hz_;
    t = host_t;
  }
  return t;
}

}  // namespace lodestone
