// The generic BLE mode: a notify characteristic carrying N little-endian float32 or integer values,
// with a small struct saying which are the magnetometer (and accelerometer, gyroscope) and scales.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "protocols/mag_scale.h"
#include "protocols/plausibility_limits.h"
#include "protocols/stream_parser.h"

namespace lodestone {

enum class GattValueType : std::uint8_t { Float32, Int16, Uint16, Int32 };
std::size_t gatt_value_bytes(GattValueType t);

struct GattValuesOptions {
  static constexpr int kMaxValues = 64;

  // For the transport: where to subscribe. An empty service means "any service that has the
  // characteristic". The decoder itself only looks at the payload.
  std::string service_uuid;
  std::string characteristic_uuid;

  GattValueType type = GattValueType::Float32;
  int count = 3;                       // values per notification
  std::array<int, 3> mag_index{0, 1, 2};
  MagScale mag_scale;                  // unit of the mag values (counts with counts_per_ut)
  std::optional<std::array<int, 3>> accel_index;
  double accel_to_ms2 = 1.0;           // kStandardGravity for values in g
  std::optional<std::array<int, 3>> gyro_index;
  double gyro_to_rads = 1.0;           // kRadPerDeg for values in deg/s
  PlausibilityLimits limits;
};

// Arduino Science Journal firmware: 3 x float32 uT on 555a0002-0013-...
GattValuesOptions science_journal_magnetometer_options();

// One feed() call is one notification of exactly count values, else truncated_packet or
// oversized_packet; a NaN or infinite float32 is nan_or_inf.
class GattValuesDecoder final : public StreamParser {
 public:
  // Throws std::invalid_argument for a count outside 1..kMaxValues, an index outside the count,
  // or a non-positive counts_per_ut.
  explicit GattValuesDecoder(GattValuesOptions options);
  using StreamParser::feed;
  void feed(std::span<const std::uint8_t> notification, double t, ParseOutput& out) override;
  void reset() override {}
  std::string_view protocol_name() const override { return "gatt"; }
  const GattValuesOptions& options() const { return options_; }

 private:
  GattValuesOptions options_;
};

}  // namespace lodestone
