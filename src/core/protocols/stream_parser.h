// The interface of every protocol parser: bytes in, samples and counted rejects out, no I/O, no
// blocking and bounded memory, so a transport can feed whatever chunks it receives.
#pragma once

#include <cstdint>
#include <span>
#include <string_view>

#include "protocols/parse_output.h"
#include "protocols/parse_stats.h"

namespace lodestone {

class StreamParser {
 public:
  virtual ~StreamParser() = default;

  // Consumes bytes that arrived at host time `t` (seconds) and appends every completed record to
  // `out`. A record split across calls is completed by a later call. Samples are stamped with `t`
  // unless the protocol carries a device clock (Shimmer3), which is then unwrapped and anchored to
  // the host time of its first packet. For packet transports (BLE) one call is one notification.
  virtual void feed(std::span<const std::uint8_t> bytes, double t, ParseOutput& out) = 0;
  void feed(std::string_view text, double t, ParseOutput& out) {
    feed(std::span<const std::uint8_t>(reinterpret_cast<const std::uint8_t*>(text.data()), text.size()),
         t, out);
  }

  // Forgets partial input and device state (after a reconnect); statistics are kept.
  virtual void reset() = 0;
  // The protocol key ("motioncal", "vectornav", ...), as protocol_kind_key() spells it.
  virtual std::string_view protocol_name() const = 0;

  const ParseStats& stats() const { return stats_; }
  void clear_stats() { stats_ = {}; }

 protected:
  ParseStats stats_;
};

}  // namespace lodestone
