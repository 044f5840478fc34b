// Shimmer3 command builders and tables. Single-byte commands are acknowledged by 0xFF before any
// response, which is how the transport sequences them.
#include "protocols/shimmer3_commands.h"

#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

namespace lodestone::shimmer3 {

int channel_bytes(std::uint8_t id) {
  if (id <= 0x1C) return id == 0x1B ? 3 : 2;            // analog, IMU, BMP180 (pressure 3), GSR
  if (id == 0x1D || id == 0x20) return 1;               // ExG status
  if (id == 0x1E || id == 0x1F || id == 0x21 || id == 0x22) return 3;  // ExG 24-bit
  if (id >= 0x23 && id <= 0x28) return 2;               // ExG 16-bit, bridge amplifier
  return 0;
}

Command inquiry_command() { return {kInquiryCommand}; }

Command set_sensors_command(std::uint32_t mask) {
  return {kSetSensorsCommand, static_cast<std::uint8_t>(mask & 0xFF), static_cast<std::uint8_t>((mask >> 8) & 0xFF),
          static_cast<std::uint8_t>((mask >> 16) & 0xFF)};
}

Command set_sampling_rate_command(double rate_hz) {
  if (!std::isfinite(rate_hz) || rate_hz <= 0.0)
    throw std::invalid_argument("Shimmer3 sampling rate must be positive");
  const double d = std::round(kClockHz / rate_hz);
  return set_sampling_divisor_command(static_cast<std::uint16_t>(d < 1.0 ? 1.0 : d > 65535.0 ? 65535.0 : d));
}

Command set_sampling_divisor_command(std::uint16_t divisor) {
  return {kSetSamplingRateCommand, static_cast<std::uint8_t>(divisor & 0xFF), static_cast<std::uint8_t>(divisor >> 8)};
}

Command start_streaming_command() { return {kStartStreamingCommand}; }
Command stop_streaming_command() { return {kStopStreamingCommand}; }
Command get_all_calibration_command() { return {kGetAllCalibrationCommand}; }

Command set_mag_gain_command(int gain_setting) {
  if (gain_setting < 1 || gain_setting > 7)
    throw std::invalid_argument("LSM303DLHC gain setting " + std::to_string(gain_setting) + " outside 1..7");
  return {kSetMagGainCommand, static_cast<std::uint8_t>(gain_setting)};
}

Command set_mag_sampling_rate_command(int rate_code) {
  if (rate_code < 0 || rate_code > 7)
    throw std::invalid_argument("LSM303DLHC rate code " + std::to_string(rate_code) + " outside 0..7");
  return {kSetMagSamplingRateCommand, static_cast<std::uint8_t>(rate_code)};
}

std::optional<MagGain> lsm303dlhc_mag_gain(int gain_setting) {
  static constexpr std::array<MagGain, 7> kGains{{
      {1100, 980}, {855, 760}, {670, 600}, {450, 400}, {400, 355}, {330, 295}, {230, 205}}};
  if (gain_setting < 1 || gain_setting > 7) return std::nullopt;
  return kGains[static_cast<std::size_t>(gain_setting - 1)];
}

}  // namespace lodestone::shimmer3
