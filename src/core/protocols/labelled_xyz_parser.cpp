// The labelled-XYZ parser. A line whose labels are complete but whose unit is unknown is rejected
// rather than guessed, since a wrong unit would scale a whole survey silently.
#include "protocols/labelled_xyz_parser.h"

#include <stdexcept>

#include "protocols/number_scan.h"

namespace lodestone {

namespace {

std::string_view ltrim(std::string_view s) {
  std::size_t i = 0;
  while (i < s.size() && (s[i] == ' ' || s[i] == '\t')) ++i;
  return s.substr(i);
}

// Reads "<axis> [:=] <number>" from the front of s.
bool read_axis(std::string_view& s, char axis, std::string_view& number) {
  s = ltrim(s);
  if (s.empty() || (s[0] != axis && s[0] != axis + ('a' - 'A'))) return false;
  s = ltrim(s.substr(1));
  if (s.empty() || (s[0] != ':' && s[0] != '=')) return false;
  s = ltrim(s.substr(1));
  std::size_t n = 0;
  while (n < s.size() && s[n] != ' ' && s[n] != '\t' && s[n] != ',' && s[n] != ';') ++n;
  number = s.substr(0, n);
  s = ltrim(s.substr(n));
  if (!s.empty() && (s[0] == ',' || s[0] == ';')) s = s.substr(1);
  return true;
}

}  // namespace

bool split_labelled_xyz(std::string_view line, std::string_view (&numbers)[3], std::string_view& unit,
                        bool& complete) {
  std::string_view s = line;
  complete = false;
  if (!read_axis(s, 'X', numbers[0])) return false;
  if (!read_axis(s, 'Y', numbers[1]) || !read_axis(s, 'Z', numbers[2])) return true;
  complete = true;
  unit = trim(s);
  return true;
}

LabelledXyzParser::LabelledXyzParser(LabelledXyzOptions options)
    : LineParser(options.max_line_bytes), options_(options) {
  if (options_.unitless.unit == MagUnit::Counts && !(options_.unitless.counts_per_ut > 0.0))
    throw std::invalid_argument("labelled xyz: counts_per_ut must be positive");
}

void LabelledXyzParser::parse_line(std::string_view line, double t, ParseOutput& out) {
  std::string_view num[3];
  std::string_view unit;
  bool complete = false;
  if (!split_labelled_xyz(line, num, unit, complete)) return reject_line(line, RejectReason::UnknownLine);
  if (!complete) return reject_line(line, RejectReason::FieldCount);

  double ut_per_unit = options_.unitless.ut_per_unit();
  if (unit.empty()) {
    if (options_.ignore_unitless) return ignore_line();
  } else {
    const auto u = mag_unit_from_key(unit);
    if (!u) return reject_line(line, RejectReason::UnknownLine);
    if (*u != MagUnit::Counts) ut_per_unit = MagScale{*u, 1.0}.ut_per_unit();
  }
  double v[3];
  for (int k = 0; k < 3; ++k) {
    const ScannedNumber x = scan_number(num[k]);
    if (x.status != NumberStatus::Ok) return reject_line(line, *reject_reason_of(x.status));
    v[k] = x.value * ut_per_unit;
  }
  RawSample s;
  s.t = t;
  s.mag = Vec3(v[0], v[1], v[2]);
  emit(s, options_.limits, line, out);
}

}  // namespace lodestone
