// The Shimmer3 BtStream response and stream parser: acks, the inquiry response (channel layout),
// the calibration read-out and data packets, decoded to LSM303DLHC magnetometer samples in uT.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "protocols/device_clock.h"
#include "protocols/plausibility_limits.h"
#include "protocols/shimmer3_calibration.h"
#include "protocols/stream_parser.h"

namespace lodestone {

// The 0x02 response: 0x02, divisor u16 LE, 4 config bytes, channel count, buffer size, channel ids.
struct Shimmer3Inquiry {
  std::uint16_t sampling_divisor = 640;  // 32768 / rate; 640 = 51.2 Hz
  std::array<std::uint8_t, 4> config{0, 0, 0x20, 0};  // byte 2 bits 7-5: mag gain (1 = +-1.3 G)
  std::uint8_t buffer_size = 1;
  std::vector<std::uint8_t> channels;

  double sampling_rate_hz() const { return sampling_divisor ? 32768.0 / sampling_divisor : 0.0; }
  int mag_gain_setting() const { return config[2] >> 5; }
};

struct Shimmer3Options {
  static constexpr int kMaxChannels = 64;  // BtStream sends at most 28 (MAX_NUM_CHANNELS)

  int timestamp_bytes = 2;  // BtStream; LogAndStream sends 3 (its counter wraps every 512 s)
  // A layout known in advance (a device configured earlier); otherwise data before the first
  // inquiry response cannot be framed and is counted as no_channel_map.
  std::optional<Shimmer3Inquiry> known_layout;
  // Apply the magnetometer block of a 0x2D read-out. Without one (or with an unusable block) the
  // datasheet gain for the inquiry's gain setting is used, zero offset and identity alignment, so
  // the sensor frame is the chip's own until the device's alignment is read.
  bool use_device_calibration = true;
  std::optional<InertialCalibration> mag_calibration;  // overrides both when set
  PlausibilityLimits limits;
};

// Framing: a frame starts with its type byte. Data packets carry no checksum, so after garbage the
// parser is "unsynchronised" and accepts a data packet only when the next packet follows it and is
// stamped a whole number of sampling periods later; an inquiry response only when it is credible
// (non-zero divisor, distinct defined channel ids); a calibration read-out (84 unverifiable bytes)
// not at all. Acks (a single 0xFF) are always taken, so junk can fake one: transports should
// reset() after the stop command has drained a stream they connected into.
// Samples are stamped by the unwrapped device clock, anchored to the host time of the first
// packet (DeviceClock).
class Shimmer3Parser final : public StreamParser {
 public:
  static constexpr std::size_t kBufferBytes = 512;  // > two of the largest frame (1 + 4 + 64 * 3)
  static constexpr std::uint32_t kTickTolerance = 3;       // timer jitter between samples, ticks
  static constexpr std::uint32_t kMaxSkippedPackets = 15;  // a device buffer overrun drops some

  explicit Shimmer3Parser(Shimmer3Options options = {});
  using StreamParser::feed;
  void feed(std::span<const std::uint8_t> bytes, double t, ParseOutput& out) override;
  void reset() override;
  std::string_view protocol_name() const override { return "shimmer3"; }

  const std::optional<Shimmer3Inquiry>& inquiry() const { return inquiry_; }
  const std::optional<Shimmer3Calibration>& calibration() const { return calibration_; }
  std::size_t data_packet_bytes() const { return packet_bytes_; }  // 0 while the layout is unknown
  const InertialCalibration& mag_calibration_in_use() const { return mag_cal_; }

 private:
  std::size_t process(double t, ParseOutput& out);
  void set_layout(const Shimmer3Inquiry* inquiry);  // null: layout unknown
  void update_mag_calibration();
  void decode_data(const std::uint8_t* p, double t, ParseOutput& out);
  bool plausible_tick_step(std::uint32_t step) const;
  static bool credible_inquiry(std::uint16_t sampling_divisor, std::span<const std::uint8_t> channels);

  Shimmer3Options options_;
  std::vector<std::uint8_t> buf_;
  bool synced_ = true;
  std::optional<Shimmer3Inquiry> inquiry_;
  std::optional<Shimmer3Calibration> calibration_;
  std::size_t packet_bytes_ = 0;
  std::array<int, 3> mag_offset_{-1, -1, -1};  // byte offsets of mag X, Y, Z in a data packet
  InertialCalibration mag_cal_;
  Eigen::Matrix3d mag_transform_ = Eigen::Matrix3d::Identity();  // counts -> uT
  // Derived from mag_cal_ by update_mag_calibration(), not per packet: usable() and the inverse
  // cost more than decoding a packet.
  bool mag_cal_usable_ = false;
  bool mag_transform_ready_ = false;
  int mag_cal_gain_setting_ = -1;  // mag_cal_ is the datasheet gain of this setting; -1: it is not
  DeviceClock clock_;
};

}  // namespace lodestone
