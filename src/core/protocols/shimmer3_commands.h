// Shimmer3 BtStream over Bluetooth Classic SPP: the command bytes a transport sends, the channel
// table that frames data packets, and the LSM303DLHC magnetometer gains.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

namespace lodestone::shimmer3 {

// Packet types and commands (ShimmerResearch/shimmer3 BtStream/shimmer.h).
inline constexpr std::uint8_t kDataPacket = 0x00;
inline constexpr std::uint8_t kInquiryCommand = 0x01;
inline constexpr std::uint8_t kInquiryResponse = 0x02;
inline constexpr std::uint8_t kSetSamplingRateCommand = 0x05;
inline constexpr std::uint8_t kStartStreamingCommand = 0x07;
inline constexpr std::uint8_t kSetSensorsCommand = 0x08;
inline constexpr std::uint8_t kStopStreamingCommand = 0x20;
inline constexpr std::uint8_t kGetAllCalibrationCommand = 0x2C;
inline constexpr std::uint8_t kAllCalibrationResponse = 0x2D;
inline constexpr std::uint8_t kSetMagGainCommand = 0x37;
inline constexpr std::uint8_t kSetMagSamplingRateCommand = 0x3A;
inline constexpr std::uint8_t kAck = 0xFF;

inline constexpr double kClockHz = 32768.0;  // timestamp ticks per second

// Sensor bitmask as one number: byte 0 | byte 1 << 8 | byte 2 << 16 (the order sent on the wire).
inline constexpr std::uint32_t kSensorAnalogAccel = 0x80;
inline constexpr std::uint32_t kSensorGyro = 0x40;             // MPU9150
inline constexpr std::uint32_t kSensorLsm303dlhcMag = 0x20;
inline constexpr std::uint32_t kSensorLsm303dlhcAccel = 0x10u << 8;
inline constexpr std::uint32_t kSensorVbatt = 0x20u << 8;
inline constexpr std::uint32_t kSensorMpu9150Accel = 0x40u << 16;
inline constexpr std::uint32_t kSensorMpu9150Mag = 0x20u << 16;

// Channel ids of the LSM303DLHC magnetometer. BtStream lists them X, Z, Y (the chip's register
// order) and sends the values in the listed order, so decoding by id is right for either order.
inline constexpr std::uint8_t kChannelMagX = 0x07;
inline constexpr std::uint8_t kChannelMagY = 0x08;
inline constexpr std::uint8_t kChannelMagZ = 0x09;

// Bytes a channel occupies in a data packet: 2 for most, 3 for BMP180 pressure and the 24-bit ExG
// channels, 1 for the ExG status bytes; 0 for an id BtStream does not define.
int channel_bytes(std::uint8_t channel_id);

using Command = std::vector<std::uint8_t>;

Command inquiry_command();                            // 0x01 -> ack, then 0x02 response
Command set_sensors_command(std::uint32_t mask);      // 0x08 + 3 mask bytes
// 0x05 + u16 LE divisor = round(32768 / rate), clamped to 1..65535; throws std::invalid_argument
// for a rate that is not finite and positive.
Command set_sampling_rate_command(double rate_hz);
Command set_sampling_divisor_command(std::uint16_t divisor);
Command start_streaming_command();                    // 0x07
Command stop_streaming_command();                     // 0x20
Command get_all_calibration_command();                // 0x2C -> ack, then 0x2D + 84 bytes
Command set_mag_gain_command(int gain_setting);       // 0x37 + 1..7; throws outside that range
Command set_mag_sampling_rate_command(int rate_code);  // 0x3A + 0..7; throws outside that range

// LSM303DLHC magnetometer sensitivity in LSB per gauss for the gain setting (GN bits, 1..7 =
// +-1.3, 1.9, 2.5, 4.0, 4.7, 5.6, 8.1 G; datasheet table 3): xy and z differ.
struct MagGain {
  double xy = 1100.0;
  double z = 980.0;
};
std::optional<MagGain> lsm303dlhc_mag_gain(int gain_setting);

}  // namespace lodestone::shimmer3
