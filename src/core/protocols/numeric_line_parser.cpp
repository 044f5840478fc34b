// The numeric-column parser: only the mapped columns are scanned, so extra columns (timestamps,
// temperatures, text) cost nothing and cannot reject a line.
#include "protocols/numeric_line_parser.h"

#include <algorithm>
#include <stdexcept>

#include "protocols/number_scan.h"

namespace lodestone {

namespace {

void check_columns(const std::array<int, 3>& c, int& needed) {
  for (int i : c) {
    if (i < 0 || i >= NumericLineParser::kMaxColumns)
      throw std::invalid_argument("numeric line column " + std::to_string(i) + " outside 0.." +
                                  std::to_string(NumericLineParser::kMaxColumns - 1));
    needed = std::max(needed, i + 1);
  }
}

bool is_letter(char c) { return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z'); }

}  // namespace

NumericLineParser::NumericLineParser(NumericLineOptions options)
    : LineParser(options.max_line_bytes), options_(options) {
  needed_columns_ = 0;
  check_columns(options_.mag_columns, needed_columns_);
  if (options_.accel_columns) check_columns(*options_.accel_columns, needed_columns_);
  if (options_.gyro_columns) check_columns(*options_.gyro_columns, needed_columns_);
  if (options_.mag_scale.unit == MagUnit::Counts && !(options_.mag_scale.counts_per_ut > 0.0))
    throw std::invalid_argument("numeric line: counts_per_ut must be positive");
  ut_per_unit_ = options_.mag_scale.ut_per_unit();
}

void NumericLineParser::parse_line(std::string_view line, double t, ParseOutput& out) {
  const std::string_view s = trim(line);
  if (s.empty()) return;
  if (s[0] == '#' || s[0] == '@' || s[0] == '%' || s.starts_with("//")) return ignore_line();

  std::array<std::string_view, kMaxColumns> f;
  std::size_t n = 0;
  switch (options_.separator) {
    case FieldSeparator::Comma: n = split_fields(s, ',', f); break;
    case FieldSeparator::Semicolon: n = split_fields(s, ';', f); break;
    case FieldSeparator::Tab: n = split_fields(s, '\t', f); break;
    case FieldSeparator::Whitespace: n = split_whitespace(s, f); break;
    case FieldSeparator::Auto: {
      const char sep = detect_separator(s);
      n = sep == ' ' ? split_whitespace(s, f) : split_fields(s, sep, f);
      break;
    }
  }

  auto field = [&](int col, double& v) -> std::optional<RejectReason> {
    const ScannedNumber x = scan_number(f[static_cast<std::size_t>(col)]);
    v = x.value;
    return reject_reason_of(x.status);
  };
  auto vec = [&](const std::array<int, 3>& cols, double scale, Vec3& v) -> std::optional<RejectReason> {
    for (int k = 0; k < 3; ++k) {
      double x = 0.0;
      if (auto bad = field(cols[static_cast<std::size_t>(k)], x)) return bad;
      v[k] = x * scale;
    }
    return std::nullopt;
  };
  auto reject = [&](RejectReason r) {
    // A header line is text where numbers should be; before the first sample it is a banner.
    if (r == RejectReason::BadNumber && is_letter(s[0])) r = RejectReason::UnknownLine;
    reject_line(line, r);
  };

  if (n < static_cast<std::size_t>(needed_columns_)) {
    if (is_letter(s[0]) && scan_number(f[0]).status == NumberStatus::Bad)
      return reject_line(line, RejectReason::UnknownLine);
    return reject_line(line, RejectReason::FieldCount);
  }
  RawSample smp;
  smp.t = t;
  if (auto bad = vec(options_.mag_columns, ut_per_unit_, smp.mag)) return reject(*bad);
  if (options_.accel_columns) {
    Vec3 a;
    if (auto bad = vec(*options_.accel_columns, options_.accel_to_ms2, a)) return reject(*bad);
    smp.accel = a;
  }
  if (options_.gyro_columns) {
    Vec3 g;
    if (auto bad = vec(*options_.gyro_columns, options_.gyro_to_rads, g)) return reject(*bad);
    smp.gyro = g;
  }
  emit(smp, options_.limits, line, out);
}

}  // namespace lodestone
