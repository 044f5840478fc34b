// Unit keys and factors for magnetometer text streams.
// Keys are case-insensitive because Arduino sketches print "uT", "uTesla" and "microtesla" alike.
#include "protocols/mag_scale.h"

#include <array>
#include <cctype>
#include <string>
#include <utility>

namespace lodestone {

std::string_view mag_unit_key(MagUnit u) {
  switch (u) {
    case MagUnit::Microtesla: return "ut";
    case MagUnit::Nanotesla: return "nt";
    case MagUnit::Tesla: return "t";
    case MagUnit::Gauss: return "gauss";
    case MagUnit::Milligauss: return "mg";
    case MagUnit::Counts: return "counts";
  }
  return "ut";
}

std::optional<MagUnit> mag_unit_from_key(std::string_view key) {
  // "µ" arrives as UTF-8 (0xC2 0xB5) or as the Greek mu (0xCE 0xBC); both mean micro.
  std::string k;
  for (std::size_t i = 0; i < key.size(); ++i) {
    const auto c = static_cast<unsigned char>(key[i]);
    if (i + 1 < key.size() && ((c == 0xC2 && static_cast<unsigned char>(key[i + 1]) == 0xB5) ||
                               (c == 0xCE && static_cast<unsigned char>(key[i + 1]) == 0xBC))) {
      k += 'u';
      ++i;
      continue;
    }
    k += static_cast<char>(std::tolower(c));
  }
  // Case matters for one pair only: "mG" is milligauss, "MG" would be megagauss; nobody sends that.
  static const std::array<std::pair<std::string_view, MagUnit>, 16> table{{
      {"ut", MagUnit::Microtesla},  {"utesla", MagUnit::Microtesla}, {"microtesla", MagUnit::Microtesla},
      {"nt", MagUnit::Nanotesla},   {"ntesla", MagUnit::Nanotesla},  {"nanotesla", MagUnit::Nanotesla},
      {"t", MagUnit::Tesla},        {"tesla", MagUnit::Tesla},
      {"g", MagUnit::Gauss},        {"gauss", MagUnit::Gauss},       {"ga", MagUnit::Gauss},
      {"mg", MagUnit::Milligauss},  {"mgauss", MagUnit::Milligauss}, {"milligauss", MagUnit::Milligauss},
      {"counts", MagUnit::Counts},  {"raw", MagUnit::Counts},
  }};
  for (const auto& [name, unit] : table)
    if (k == name) return unit;
  return std::nullopt;
}

double MagScale::ut_per_unit() const {
  switch (unit) {
    case MagUnit::Microtesla: return 1.0;
    case MagUnit::Nanotesla: return 1e-3;
    case MagUnit::Tesla: return 1e6;
    case MagUnit::Gauss: return kUtPerGauss;
    case MagUnit::Milligauss: return kUtPerGauss * 1e-3;
    case MagUnit::Counts: return counts_per_ut > 0.0 ? 1.0 / counts_per_ut : 0.0;
  }
  return 1.0;
}

}  // namespace lodestone
