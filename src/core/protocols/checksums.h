// The checksums of the sensor protocols: NMEA XOR (VectorNav "*hh"), VectorNav CRC-16 ("*hhhh")
// and the MotionCal calibration packet CRC-16.
#pragma once

#include <cstdint>
#include <span>
#include <string_view>

namespace lodestone {

// XOR of every byte: the NMEA checksum of the text between '$' and '*'.
std::uint8_t nmea_xor_checksum(std::string_view text);

// CRC-16/XMODEM (poly 0x1021, init 0, no reflection), VectorNav's 16-bit option.
// Check value: "123456789" -> 0x31C3.
std::uint16_t crc16_xmodem(std::span<const std::uint8_t> bytes);
std::uint16_t crc16_xmodem(std::string_view text);

// CRC-16/MODBUS (reflected poly 0xA001, init 0xFFFF), as MotionCal appends to its calibration
// packet. Check value: "123456789" -> 0x4B37. Appended little-endian, the CRC over the whole
// message is 0, which is how the receiving sketch verifies it.
std::uint16_t crc16_modbus(std::span<const std::uint8_t> bytes);

}  // namespace lodestone
