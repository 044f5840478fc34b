// Nordic Thingy:52 motion raw-data notifications (EF680406-...): 9 little-endian int16 values,
// accelerometer Q6.10 g, gyroscope Q11.5 deg/s, compass Q12.4 uT.
#pragma once

#include <array>
#include <cstdint>
#include <string_view>

#include "protocols/plausibility_limits.h"
#include "protocols/stream_parser.h"

namespace lodestone {

inline constexpr std::size_t kThingyRawDataBytes = 18;
// Fraction bits of the raw-data Q formats (drv_motion.h RAW_Q_FORMAT_*_COMMA_BITS). One third-party
// decoder divides the gyroscope by 256; the firmware says 5 bits, i.e. 32.
inline constexpr int kThingyAccelFractionBits = 10;
inline constexpr int kThingyGyroFractionBits = 5;
inline constexpr int kThingyCompassFractionBits = 4;

struct Thingy52Options {
  PlausibilityLimits limits;
};

// One feed() call is one notification: exactly 18 bytes, else truncated_packet / oversized_packet.
class Thingy52RawDecoder final : public StreamParser {
 public:
  explicit Thingy52RawDecoder(Thingy52Options options = {}) : options_(options) {}
  using StreamParser::feed;
  void feed(std::span<const std::uint8_t> notification, double t, ParseOutput& out) override;
  void reset() override {}
  std::string_view protocol_name() const override { return "thingy52"; }

 private:
  Thingy52Options options_;
};

// The motion configuration characteristic (EF680401-...), 9 bytes packed little-endian:
// pedometer interval ms, temperature interval ms, compass interval ms (100..5000), motion
// processing frequency Hz (1..200, the raw-data rate), wake-on-motion. The firmware rejects the
// whole write when any value is outside its range, so the builder throws std::invalid_argument.
struct Thingy52MotionConfig {
  std::uint16_t pedometer_interval_ms = 1000;
  std::uint16_t temperature_interval_ms = 1000;
  std::uint16_t compass_interval_ms = 100;
  std::uint16_t motion_frequency_hz = 100;
  bool wake_on_motion = false;
};
std::array<std::uint8_t, 9> thingy52_motion_config_bytes(const Thingy52MotionConfig& c);

}  // namespace lodestone
