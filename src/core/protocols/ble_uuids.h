// GATT UUIDs of the Bluetooth LE magnetometer profiles Lodestone decodes, lower-case as Qt prints
// them, and the descriptor write that enables notifications.
#pragma once

#include <array>
#include <cstdint>
#include <string_view>

namespace lodestone::ble {

// Client Characteristic Configuration descriptor: write {0x01, 0x00} to enable notifications.
inline constexpr std::uint16_t kClientConfigDescriptor = 0x2902;
inline constexpr std::array<std::uint8_t, 2> kEnableNotifications{0x01, 0x00};

// Nordic Thingy:52 motion service (Nordic-Thingy52-FW ble_tms.h, base EF68xxxx-9B35-...).
inline constexpr std::string_view kThingyMotionService = "ef680400-9b35-4933-9b10-52ffa9740042";
inline constexpr std::string_view kThingyMotionConfig = "ef680401-9b35-4933-9b10-52ffa9740042";
inline constexpr std::string_view kThingyRawData = "ef680406-9b35-4933-9b10-52ffa9740042";  // notify

// Nordic UART Service: the device sends text on TX (notify) in chunks of the ATT payload size
// (20 bytes at the default MTU), so a line parser behind it reassembles lines.
inline constexpr std::string_view kNordicUartService = "6e400001-b5a3-f393-e0a9-e50e24dcca9e";
inline constexpr std::string_view kNordicUartRx = "6e400002-b5a3-f393-e0a9-e50e24dcca9e";  // host writes
inline constexpr std::string_view kNordicUartTx = "6e400003-b5a3-f393-e0a9-e50e24dcca9e";  // notify

// Arduino Science Journal firmware (Nano 33 BLE Sense): magnetometer as 3 x float32 LE in uT.
inline constexpr std::string_view kScienceJournalService = "555a0002-0000-467a-9538-01f0652c74e8";
inline constexpr std::string_view kScienceJournalMagnetometer = "555a0002-0013-467a-9538-01f0652c74e8";

}  // namespace lodestone::ble
