// What a protocol parser appends to: samples, plus the non-sample records some protocols carry
// (MotionCal calibration echoes, Shimmer3 acknowledgements and responses).
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "field/raw_sample.h"

namespace lodestone {

// The calibration a MotionCal-compatible sketch reports it is using (`Cal1:` and `Cal2:` lines),
// echoed after the host sends a calibration packet; the calibration page compares it to what it
// sent. Values are as the sketch prints them (Adafruit_Sensor_Calibration: m/s^2, rad/s, uT).
struct CalibrationEcho {
  enum class Kind : std::uint8_t { Offsets /* Cal1 */, SoftIron /* Cal2 */ };
  double t = 0.0;  // host time, seconds
  Kind kind = Kind::Offsets;
  Vec3 accel_zero_g = Vec3::Zero();                     // Cal1
  Vec3 gyro_zero_rate = Vec3::Zero();                   // Cal1
  Vec3 hard_iron_ut = Vec3::Zero();                     // Cal1
  double field_ut = 0.0;                                // Cal1
  Eigen::Matrix3d soft_iron = Eigen::Matrix3d::Identity();  // Cal2, row-major on the wire
};

// A device message that carries no sample; a transport uses these to sequence its commands.
enum class DeviceEventKind : std::uint8_t {
  Ack,                 // Shimmer3 0xFF: the previous command was processed
  InquiryResponse,     // Shimmer3 0x02: the channel layout is now known
  CalibrationReadout,  // Shimmer3 0x2D: the stored calibration is now applied
};
struct DeviceEvent {
  double t = 0.0;  // host time, seconds
  DeviceEventKind kind = DeviceEventKind::Ack;
};

struct ParseOutput {
  std::vector<RawSample> samples;
  std::vector<CalibrationEcho> calibration_echoes;
  std::vector<DeviceEvent> events;

  void clear() {
    samples.clear();
    calibration_echoes.clear();
    events.clear();
  }
  bool empty() const { return samples.empty() && calibration_echoes.empty() && events.empty(); }
};

}  // namespace lodestone
