// The MotionCal line parser. Integer `Raw:` fields must fit int16, as the sketch's counts do: a
// larger value is a corrupt line, not a strong field.
#include "protocols/motioncal_parser.h"

#include <array>

#include "protocols/mag_scale.h"
#include "protocols/number_scan.h"

namespace lodestone {

namespace {

bool starts_with(std::string_view s, std::string_view prefix) {
  return s.size() >= prefix.size() && s.compare(0, prefix.size(), prefix) == 0;
}

}  // namespace

MotionCalParser::MotionCalParser(MotionCalOptions options)
    : LineParser(options.max_line_bytes), options_(options) {}

void MotionCalParser::reset() {
  LineParser::reset();
  seen_uni_ = false;
}

void MotionCalParser::parse_line(std::string_view line, double t, ParseOutput& out) {
  const std::string_view s = trim(line);
  if (starts_with(s, "Raw:")) {
    const bool wanted = options_.sample_lines == MotionCalSampleLines::RawOnly ||
                        (options_.sample_lines == MotionCalSampleLines::Auto && !seen_uni_);
    return wanted ? parse_raw(line, s.substr(4), t, out) : ignore_line();
  }
  if (starts_with(s, "Uni:")) {
    if (options_.sample_lines == MotionCalSampleLines::RawOnly) return ignore_line();
    seen_uni_ = true;
    return parse_uni(line, s.substr(4), t, out);
  }
  if (starts_with(s, "Cal1:")) return parse_cal(line, s.substr(5), false, t, out);
  if (starts_with(s, "Cal2:")) return parse_cal(line, s.substr(5), true, t, out);
  if (starts_with(s, "Orientation:")) return ignore_line();
  reject_line(line, RejectReason::UnknownLine);
}

void MotionCalParser::parse_raw(std::string_view line, std::string_view body, double t, ParseOutput& out) {
  std::array<std::string_view, 9> f;
  if (split_fields(body, ',', f) != f.size()) return reject_line(line, RejectReason::FieldCount);
  std::array<double, 9> v{};
  std::size_t integers = 0;
  if (const auto bad = scan_numbers(f, v, &integers)) return reject_line(line, *bad);

  RawSample s;
  s.t = t;
  if (integers == v.size()) {
    for (double x : v)
      if (x < -32768.0 || x > 32767.0) return reject_line(line, RejectReason::OutOfRange);
    const double accel = kMotionCalSketchGravity / kMotionCalAccelCountsPerG;
    const double gyro = kRadPerDeg / kMotionCalGyroCountsPerDps;
    const double mag = 1.0 / kMotionCalMagCountsPerUt;
    s.accel = Vec3(v[0] * accel, v[1] * accel, v[2] * accel);
    s.gyro = Vec3(v[3] * gyro, v[4] * gyro, v[5] * gyro);
    s.mag = Vec3(v[6] * mag, v[7] * mag, v[8] * mag);
  } else if (integers == 0) {
    s.accel = Vec3(v[0], v[1], v[2]);
    s.gyro = Vec3(v[3] * kRadPerDeg, v[4] * kRadPerDeg, v[5] * kRadPerDeg);
    s.mag = Vec3(v[6], v[7], v[8]);
  } else {
    return reject_line(line, RejectReason::BadNumber);
  }
  emit(s, options_.limits, line, out);
}

void MotionCalParser::parse_uni(std::string_view line, std::string_view body, double t, ParseOutput& out) {
  std::array<std::string_view, 9> f;
  if (split_fields(body, ',', f) != f.size()) return reject_line(line, RejectReason::FieldCount);
  std::array<double, 9> v{};
  if (const auto bad = scan_numbers(f, v)) return reject_line(line, *bad);
  RawSample s;
  s.t = t;
  s.accel = Vec3(v[0], v[1], v[2]);
  s.gyro = Vec3(v[3], v[4], v[5]);
  s.mag = Vec3(v[6], v[7], v[8]);
  emit(s, options_.limits, line, out);
}

void MotionCalParser::parse_cal(std::string_view line, std::string_view body, bool soft_iron, double t,
                                ParseOutput& out) {
  std::array<std::string_view, 10> f;
  const std::size_t expected = soft_iron ? 9 : 10;
  if (split_fields(body, ',', f) != expected) return reject_line(line, RejectReason::FieldCount);
  std::array<double, 10> v{};
  if (const auto bad = scan_numbers(std::span(f).first(expected), v)) return reject_line(line, *bad);
  CalibrationEcho e;
  e.t = t;
  if (soft_iron) {
    e.kind = CalibrationEcho::Kind::SoftIron;
    e.soft_iron << v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7], v[8];
  } else {
    e.kind = CalibrationEcho::Kind::Offsets;
    e.accel_zero_g = Vec3(v[0], v[1], v[2]);
    e.gyro_zero_rate = Vec3(v[3], v[4], v[5]);
    e.hard_iron_ut = Vec3(v[6], v[7], v[8]);
    e.field_ut = v[9];
  }
  out.calibration_echoes.push_back(e);
  ++stats_.records;
}

}  // namespace lodestone
