// A Lodestone calibration in the form a MotionCal-compatible sketch stores (the 68-byte packet's
// content) and the check that the device's Cal1/Cal2 echo is what was sent.
#pragma once

#include "calibration/calibration.h"
#include "protocols/motioncal_calibration_packet.h"
#include "protocols/parse_output.h"

namespace lodestone {

// Hard iron, field and soft-iron matrix of `calibration`; accelerometer and gyroscope zeros are 0
// as MotionCal sends them.
MotionCalCalibration to_motioncal(const Calibration& calibration);

// The sketch prints its floats in text (Arduino's Serial.print(float) gives 2 decimals unless told
// otherwise) and the packet carries float32, so equality is within half a unit of the second
// decimal plus float32 rounding. ours: 0.01 is well below the 0.5 uT sensor noise.
inline constexpr double kEchoToleranceUt = 0.01;
inline constexpr double kEchoToleranceMatrix = 0.01;

// Cal1 (offsets, field) against what was sent.
bool offsets_echo_matches(const MotionCalCalibration& sent, const CalibrationEcho& echo);
// Cal2 (soft-iron matrix) against what was sent.
bool soft_iron_echo_matches(const MotionCalCalibration& sent, const CalibrationEcho& echo);

}  // namespace lodestone
