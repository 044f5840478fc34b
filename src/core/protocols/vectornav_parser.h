// VectorNav ASCII output ($VNYMR, $VNMAR, $VNMAG) with the checksum verified: magnetometer in gauss
// converted to uT, acceleration in m/s^2, angular rate in rad/s, yaw/pitch/roll as an orientation.
#pragma once

#include <cstddef>
#include <string_view>

#include "protocols/line_parser.h"

namespace lodestone {

struct VectorNavOptions {
  // VectorNav always appends "*hh" (or "*hhhh" in CRC-16 mode); a sentence without one was cut.
  bool require_checksum = true;
  // $VNYMR carries yaw, pitch, roll (NED, 3-2-1); stored as a device-to-ENU orientation so tilt
  // compensation sees the sensor's attitude estimate rather than the noisier raw accelerometer.
  bool orientation_from_ypr = true;
  PlausibilityLimits limits;
  std::size_t max_line_bytes = 256;
};

// $VNYMR,yaw,pitch,roll,magX,magY,magZ,accX,accY,accZ,gyrX,gyrY,gyrZ*hh  (async output type 14)
// $VNMAR,magX,magY,magZ,accX,accY,accZ,gyrX,gyrY,gyrZ*hh                   (type 13)
// $VNMAG,magX,magY,magZ*hh                                                 (type 10)
// Any text before '$' is skipped (a port opened mid-line). Other $VN sentences with a good checksum
// (register replies, $VNERR) are ignored; sentences of other talkers are unknown lines.
class VectorNavParser final : public LineParser {
 public:
  explicit VectorNavParser(VectorNavOptions options = {});
  std::string_view protocol_name() const override { return "vectornav"; }

 protected:
  void parse_line(std::string_view line, double t, ParseOutput& out) override;

 private:
  VectorNavOptions options_;
};

// The payload between '$' and '*' when the checksum (2 hex digits XOR, or 4 hex digits CRC-16) is
// correct; an empty view otherwise. `found` says whether the line has a '$' at all.
std::string_view verified_nmea_payload(std::string_view line, bool require_checksum, bool& found);

}  // namespace lodestone
