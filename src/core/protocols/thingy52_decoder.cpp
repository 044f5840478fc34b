// Thingy:52 raw motion decoding. The payload has no framing of its own, so its length is the only
// check available; a wrong length means a different characteristic or a truncated write.
#include "protocols/thingy52_decoder.h"

#include <stdexcept>
#include <string>

#include "protocols/mag_scale.h"

namespace lodestone {

namespace {
double le_int16(const std::uint8_t* p) { return static_cast<std::int16_t>(p[0] | (p[1] << 8)); }

void put_u16(std::uint8_t* p, std::uint16_t v) {
  p[0] = static_cast<std::uint8_t>(v & 0xFF);
  p[1] = static_cast<std::uint8_t>(v >> 8);
}
}  // namespace

void Thingy52RawDecoder::feed(std::span<const std::uint8_t> n, double t, ParseOutput& out) {
  if (n.size() < kThingyRawDataBytes) return stats_.reject(RejectReason::TruncatedPacket);
  if (n.size() > kThingyRawDataBytes) return stats_.reject(RejectReason::OversizedPacket);
  const std::uint8_t* p = n.data();
  const double accel = kStandardGravity / (1 << kThingyAccelFractionBits);
  const double gyro = kRadPerDeg / (1 << kThingyGyroFractionBits);
  const double mag = 1.0 / (1 << kThingyCompassFractionBits);
  RawSample s;
  s.t = t;
  s.accel = Vec3(le_int16(p), le_int16(p + 2), le_int16(p + 4)) * accel;
  s.gyro = Vec3(le_int16(p + 6), le_int16(p + 8), le_int16(p + 10)) * gyro;
  s.mag = Vec3(le_int16(p + 12), le_int16(p + 14), le_int16(p + 16)) * mag;
  if (const auto bad = options_.limits.check(s)) return stats_.reject(*bad);
  out.samples.push_back(s);
  ++stats_.accepted;
}

std::array<std::uint8_t, 9> thingy52_motion_config_bytes(const Thingy52MotionConfig& c) {
  std::array<std::uint8_t, 9> b{};
  auto checked = [](std::uint16_t v, std::uint16_t lo, std::uint16_t hi, const char* what) {
    if (v < lo || v > hi)
      throw std::invalid_argument(std::string("Thingy:52 ") + what + " " + std::to_string(v) + " outside " +
                                  std::to_string(lo) + ".." + std::to_string(hi));
    return v;
  };
  put_u16(&b[0], checked(c.pedometer_interval_ms, 100, 5000, "pedometer interval"));
  put_u16(&b[2], checked(c.temperature_interval_ms, 100, 5000, "temperature interval"));
  put_u16(&b[4], checked(c.compass_interval_ms, 100, 5000, "compass interval"));
  put_u16(&b[6], checked(c.motion_frequency_hz, 1, 200, "motion frequency"));
  b[8] = c.wake_on_motion ? 1 : 0;
  return b;
}

}  // namespace lodestone
