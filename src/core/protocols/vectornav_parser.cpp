// The VectorNav parser. The checksum covers every byte between '$' and '*', so it is verified on
// the raw text before any field is looked at.
#include "protocols/vectornav_parser.h"

#include <array>
#include <charconv>

#include <Eigen/Geometry>

#include "protocols/checksums.h"
#include "protocols/mag_scale.h"
#include "protocols/number_scan.h"

namespace lodestone {

namespace {

bool parse_hex(std::string_view s, unsigned& v) {
  if (s.empty()) return false;
  for (char c : s)
    if (!((c >= '0' && c <= '9') || (c >= 'a' && c <= 'f') || (c >= 'A' && c <= 'F'))) return false;
  const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v, 16);
  return ec == std::errc() && p == s.data() + s.size();
}

// Device (VectorNav body: x forward, y right, z down) to ENU world, from NED yaw-pitch-roll.
Eigen::Quaterniond orientation_from_ypr(double yaw_deg, double pitch_deg, double roll_deg) {
  const Eigen::Quaterniond ned_from_body = Eigen::AngleAxisd(yaw_deg * kRadPerDeg, Vec3::UnitZ()) *
                                           Eigen::AngleAxisd(pitch_deg * kRadPerDeg, Vec3::UnitY()) *
                                           Eigen::AngleAxisd(roll_deg * kRadPerDeg, Vec3::UnitX());
  Eigen::Matrix3d enu_from_ned;
  enu_from_ned << 0, 1, 0, 1, 0, 0, 0, 0, -1;  // a proper rotation (det +1)
  return (Eigen::Quaterniond(enu_from_ned) * ned_from_body).normalized();
}

}  // namespace

std::string_view verified_nmea_payload(std::string_view line, bool require_checksum, bool& found) {
  const std::size_t dollar = line.find('$');
  found = dollar != std::string_view::npos;
  if (!found) return {};
  const std::string_view body = line.substr(dollar + 1);
  const std::size_t star = body.rfind('*');
  if (star == std::string_view::npos) return require_checksum ? std::string_view{} : trim(body);
  const std::string_view payload = body.substr(0, star);
  const std::string_view cs = trim(body.substr(star + 1));
  unsigned given = 0;
  if (!parse_hex(cs, given)) return {};
  if (cs.size() == 2 && given == nmea_xor_checksum(payload)) return payload;
  if (cs.size() == 4 && given == crc16_xmodem(payload)) return payload;
  return {};
}

VectorNavParser::VectorNavParser(VectorNavOptions options)
    : LineParser(options.max_line_bytes), options_(options) {}

void VectorNavParser::parse_line(std::string_view line, double t, ParseOutput& out) {
  bool found = false;
  const std::string_view payload = verified_nmea_payload(line, options_.require_checksum, found);
  if (!found) return reject_line(line, RejectReason::UnknownLine);
  if (payload.empty()) return reject_line(line, RejectReason::Checksum);

  std::array<std::string_view, 16> f;
  const std::size_t n = split_fields(payload, ',', f);
  const std::string_view type = f[0];
  struct Layout {
    std::string_view type;
    std::size_t first_mag;  // field index of magX
    std::size_t fields;     // including the type
  };
  static constexpr std::array<Layout, 3> kLayouts{{{"VNYMR", 4, 13}, {"VNMAR", 1, 10}, {"VNMAG", 1, 4}}};
  const Layout* layout = nullptr;
  for (const Layout& l : kLayouts)
    if (type == l.type) layout = &l;
  if (!layout) return type.starts_with("VN") ? ignore_line() : reject_line(line, RejectReason::UnknownLine);
  const std::size_t first = layout->first_mag, expected = layout->fields;
  if (n != expected) return reject_line(line, RejectReason::FieldCount);

  std::array<double, 12> v{};
  if (const auto bad = scan_numbers(std::span(f).subspan(1, expected - 1), v)) return reject_line(line, *bad);
  const double* m = v.data() + (first - 1);
  RawSample s;
  s.t = t;
  s.mag = Vec3(m[0], m[1], m[2]) * kUtPerGauss;
  if (expected >= 10) {
    s.accel = Vec3(m[3], m[4], m[5]);
    s.gyro = Vec3(m[6], m[7], m[8]);
  }
  if (type == "VNYMR" && options_.orientation_from_ypr) s.orientation = orientation_from_ypr(v[0], v[1], v[2]);
  emit(s, options_.limits, line, out);
}

}  // namespace lodestone
