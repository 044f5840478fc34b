// Plain numeric lines (CSV, TSV, space separated) with a user-chosen column map and unit: the mode
// for any sketch or logger that prints numbers without a recognised prefix.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string_view>

#include "protocols/line_parser.h"
#include "protocols/mag_scale.h"

namespace lodestone {

enum class FieldSeparator : std::uint8_t { Auto, Comma, Semicolon, Tab, Whitespace };

struct NumericLineOptions {
  // Auto: ',' if the line has one, else ';', else runs of spaces and tabs.
  FieldSeparator separator = FieldSeparator::Auto;
  std::array<int, 3> mag_columns{0, 1, 2};  // zero-based columns of mag x, y, z
  MagScale mag_scale;                        // uT, gauss, mG, nT, or counts with counts_per_ut
  std::optional<std::array<int, 3>> accel_columns;
  double accel_to_ms2 = 1.0;  // kStandardGravity when the columns are in g
  std::optional<std::array<int, 3>> gyro_columns;
  double gyro_to_rads = 1.0;  // kRadPerDeg when the columns are in deg/s
  PlausibilityLimits limits;
  std::size_t max_line_bytes = 512;
};

// Lines starting with '#', '@' (HyperIMU file headers), '%' or "//" are comments (ignored). A line
// whose first field starts with a letter and does not scan is a header ("mx,my,mz", "X\tY\tZ").
class NumericLineParser final : public LineParser {
 public:
  static constexpr int kMaxColumns = 64;

  // Throws std::invalid_argument for a column outside [0, kMaxColumns) or a non-positive
  // counts_per_ut with MagUnit::Counts.
  explicit NumericLineParser(NumericLineOptions options = {});
  std::string_view protocol_name() const override { return "numeric"; }

 protected:
  void parse_line(std::string_view line, double t, ParseOutput& out) override;

 private:
  NumericLineOptions options_;
  double ut_per_unit_ = 1.0;
  int needed_columns_ = 3;
};

}  // namespace lodestone
