// Magnetometer units a user can pick for a text stream, and the conversion to microtesla that every
// parser applies at the edge (the program works in uT only).
#pragma once

#include <optional>
#include <string_view>

namespace lodestone {

inline constexpr double kStandardGravity = 9.80665;  // m/s^2 per g
inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kRadPerDeg = kPi / 180.0;
inline constexpr double kUtPerGauss = 100.0;          // 1 G = 100 uT

enum class MagUnit { Microtesla, Nanotesla, Tesla, Gauss, Milligauss, Counts };

// "ut", "nt", "t", "gauss", "mg", "counts"; the parse also takes "uT", "G", "mG", "µT" and alike.
std::string_view mag_unit_key(MagUnit u);
std::optional<MagUnit> mag_unit_from_key(std::string_view key);

struct MagScale {
  MagUnit unit = MagUnit::Microtesla;
  double counts_per_ut = 1.0;  // only for Counts: sensor LSB per uT (e.g. 30 for a QMC5883L at 8 G)

  double ut_per_unit() const;
  double to_ut(double v) const { return v * ut_per_unit(); }
};

}  // namespace lodestone
