// The Arduino example formats that label each axis: `X: .. Y: .. Z: .. uT` (Adafruit HMC5883),
// `X: f \tY: f \tZ: f uTesla` (Adafruit LIS3MDL) and `X: int Y: int Z: int` (QMC5883LCompass).
#pragma once

#include <cstddef>
#include <string_view>

#include "protocols/line_parser.h"
#include "protocols/mag_scale.h"

namespace lodestone {

struct LabelledXyzOptions {
  // Lines without a unit suffix hold raw counts: QMC5883LCompass initialises the chip at +-8 G,
  // 3000 LSB/G = 30 LSB/uT (the datasheet's 12000 LSB/G is the +-2 G range).
  MagScale unitless{MagUnit::Counts, 30.0};
  // The LIS3MDL demo prints a raw-count line before each uTesla line; keep only the latter.
  bool ignore_unitless = false;
  PlausibilityLimits limits;
  std::size_t max_line_bytes = 256;
};

// Labels are X, Y, Z in that order (either case) followed by ':' or '='; fields may be separated
// by spaces, tabs, ',' or ';'. The optional unit after Z is any mag_unit_from_key() spelling
// ("uT", "uTesla", "µT", "G", "mG", "nT"); an unrecognised unit rejects the line as unknown.
class LabelledXyzParser final : public LineParser {
 public:
  // Throws std::invalid_argument for a non-positive counts_per_ut with MagUnit::Counts.
  explicit LabelledXyzParser(LabelledXyzOptions options = {});
  std::string_view protocol_name() const override { return "xyz"; }

 protected:
  void parse_line(std::string_view line, double t, ParseOutput& out) override;

 private:
  LabelledXyzOptions options_;
};

// Splits a labelled line into its three number fields and the unit suffix; false when the line
// does not start with an X label. `complete` is false when Y or Z is missing. Used by the detector.
bool split_labelled_xyz(std::string_view line, std::string_view (&numbers)[3], std::string_view& unit,
                        bool& complete);

}  // namespace lodestone
