// Every protocol Lodestone parses, by the key used in source URIs (`protocol=motioncal`), with the
// options of each and a factory, so a transport can build its parser from a URI or a detection.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string_view>

#include "protocols/gatt_values_decoder.h"
#include "protocols/labelled_xyz_parser.h"
#include "protocols/motioncal_parser.h"
#include "protocols/numeric_line_parser.h"
#include "protocols/shimmer3_parser.h"
#include "protocols/stream_parser.h"
#include "protocols/thingy52_decoder.h"
#include "protocols/vectornav_parser.h"

namespace lodestone {

enum class ProtocolKind : std::uint8_t { MotionCal, VectorNav, LabelledXyz, NumericLines, Shimmer3, Thingy52, GattValues };

// "motioncal", "vectornav", "xyz", "numeric", "shimmer3", "thingy52", "gatt".
std::string_view protocol_kind_key(ProtocolKind k);
// The keys above (case-insensitive) and aliases: "adafruit", "ahrs", "nmea", "vnymr", "arduino",
// "labelled", "csv", "tsv", "columns", "shimmer", "thingy".
std::optional<ProtocolKind> protocol_kind_from_key(std::string_view key);
// Text-line protocols: usable over a serial port or the Nordic UART Service, and detectable.
bool is_line_protocol(ProtocolKind k);

struct ProtocolOptions {
  ProtocolKind kind = ProtocolKind::MotionCal;
  MotionCalOptions motioncal;
  VectorNavOptions vectornav;
  LabelledXyzOptions labelled;
  NumericLineOptions numeric;
  Shimmer3Options shimmer3;
  Thingy52Options thingy52;
  GattValuesOptions gatt;
};

// The parser for options.kind with its options; throws std::invalid_argument as its constructor does.
std::unique_ptr<StreamParser> make_parser(const ProtocolOptions& options);

}  // namespace lodestone
