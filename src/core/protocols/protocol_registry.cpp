// Protocol keys and the parser factory. Keys are stable: they appear in saved source URIs.
#include "protocols/protocol_registry.h"

#include <array>
#include <cctype>
#include <string>
#include <utility>

namespace lodestone {

std::string_view protocol_kind_key(ProtocolKind k) {
  switch (k) {
    case ProtocolKind::MotionCal: return "motioncal";
    case ProtocolKind::VectorNav: return "vectornav";
    case ProtocolKind::LabelledXyz: return "xyz";
    case ProtocolKind::NumericLines: return "numeric";
    case ProtocolKind::Shimmer3: return "shimmer3";
    case ProtocolKind::Thingy52: return "thingy52";
    case ProtocolKind::GattValues: return "gatt";
  }
  return "motioncal";
}

std::optional<ProtocolKind> protocol_kind_from_key(std::string_view key) {
  std::string k;
  for (char c : key) k += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  static const std::array<std::pair<std::string_view, ProtocolKind>, 18> table{{
      {"motioncal", ProtocolKind::MotionCal},   {"adafruit", ProtocolKind::MotionCal},
      {"ahrs", ProtocolKind::MotionCal},        {"vectornav", ProtocolKind::VectorNav},
      {"nmea", ProtocolKind::VectorNav},        {"vnymr", ProtocolKind::VectorNav},
      {"xyz", ProtocolKind::LabelledXyz},       {"arduino", ProtocolKind::LabelledXyz},
      {"labelled", ProtocolKind::LabelledXyz},  {"numeric", ProtocolKind::NumericLines},
      {"csv", ProtocolKind::NumericLines},      {"tsv", ProtocolKind::NumericLines},
      {"columns", ProtocolKind::NumericLines},  {"shimmer3", ProtocolKind::Shimmer3},
      {"shimmer", ProtocolKind::Shimmer3},      {"thingy52", ProtocolKind::Thingy52},
      {"thingy", ProtocolKind::Thingy52},       {"gatt", ProtocolKind::GattValues},
  }};
  for (const auto& [name, kind] : table)
    if (k == name) return kind;
  return std::nullopt;
}

bool is_line_protocol(ProtocolKind k) {
  return k == ProtocolKind::MotionCal || k == ProtocolKind::VectorNav || k == ProtocolKind::LabelledXyz ||
         k == ProtocolKind::NumericLines;
}

std::unique_ptr<StreamParser> make_parser(const ProtocolOptions& o) {
  switch (o.kind) {
    case ProtocolKind::MotionCal: return std::make_unique<MotionCalParser>(o.motioncal);
    case ProtocolKind::VectorNav: return std::make_unique<VectorNavParser>(o.vectornav);
    case ProtocolKind::LabelledXyz: return std::make_unique<LabelledXyzParser>(o.labelled);
    case ProtocolKind::NumericLines: return std::make_unique<NumericLineParser>(o.numeric);
    case ProtocolKind::Shimmer3: return std::make_unique<Shimmer3Parser>(o.shimmer3);
    case ProtocolKind::Thingy52: return std::make_unique<Thingy52RawDecoder>(o.thingy52);
    case ProtocolKind::GattValues: return std::make_unique<GattValuesDecoder>(o.gatt);
  }
  return std::make_unique<MotionCalParser>(o.motioncal);
}

}  // namespace lodestone
