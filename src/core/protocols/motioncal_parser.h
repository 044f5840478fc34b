// MotionCal / Adafruit AHRS serial lines: `Raw:` (9 int16 counts, or the float variant of
// calibrated_orientation.ino), `Uni:` (SI units) and the `Cal1:`/`Cal2:` calibration echoes.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string_view>

#include "protocols/line_parser.h"

namespace lodestone {

// The integer encoding of `Raw:` used by MotionCal and Adafruit_AHRS calibration.ino.
inline constexpr double kMotionCalAccelCountsPerG = 8192.0;
// The sketch encodes m/s^2 * 8192 / 9.8, so decoding with 9.8 (not 9.80665) restores its value.
inline constexpr double kMotionCalSketchGravity = 9.8;
inline constexpr double kMotionCalGyroCountsPerDps = 16.0;
inline constexpr double kMotionCalMagCountsPerUt = 10.0;

// Which sample lines to use. Adafruit's calibration.ino prints a `Raw:` and a `Uni:` line for every
// reading; taking both would double the sample rate with near-duplicates.
enum class MotionCalSampleLines : std::uint8_t {
  Auto,     // Raw: lines until the first Uni: line, then Uni: only (their floats are finer than
            // the 0.1 uT counts); the reading in flight at the switch may appear twice
  RawOnly,  // what MotionCal itself reads
  UniOnly,
};

struct MotionCalOptions {
  MotionCalSampleLines sample_lines = MotionCalSampleLines::Auto;
  PlausibilityLimits limits;
  // The longest valid line (the float `Raw:` with 9 wide values) is about 120 bytes.
  std::size_t max_line_bytes = 256;
};

// Line types:
//   Raw:ax,ay,az,gx,gy,gz,mx,my,mz        int16 counts (8192/g, 16 per deg/s, 10 per uT)
//   Raw: f, f, f, f, f, f, f, f, f        m/s^2, deg/s, uT (all nine written with a point)
//   Uni:f,f,f,f,f,f,f,f,f                 m/s^2, rad/s, uT
//   Cal1:3 accel zero-g, 3 gyro zero-rate, 3 hard iron uT, field uT   -> CalibrationEcho
//   Cal2:9 soft-iron values, row-major                                -> CalibrationEcho
//   Orientation: h p r                    ignored (the host computes its own)
// A `Raw:` line mixing integer and decimal fields is rejected as bad_number: it is neither variant,
// and guessing would scale it by the wrong unit.
class MotionCalParser final : public LineParser {
 public:
  explicit MotionCalParser(MotionCalOptions options = {});
  std::string_view protocol_name() const override { return "motioncal"; }
  void reset() override;

 protected:
  void parse_line(std::string_view line, double t, ParseOutput& out) override;

 private:
  void parse_raw(std::string_view line, std::string_view body, double t, ParseOutput& out);
  void parse_uni(std::string_view line, std::string_view body, double t, ParseOutput& out);
  void parse_cal(std::string_view line, std::string_view body, bool soft_iron, double t, ParseOutput& out);

  MotionCalOptions options_;
  bool seen_uni_ = false;
};

}  // namespace lodestone
