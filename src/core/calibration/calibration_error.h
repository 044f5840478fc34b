// The typed exception every calibration fit throws on input it cannot calibrate from (too few
// samples, a plane where a sphere is needed, a stuck axis, NaN), so no caller ever gets a wrong offset.
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>

namespace lodestone {

class CalibrationError : public std::runtime_error {
 public:
  enum class Code {
    TooFewSamples,   // fewer than the model's minimum
    NonFinite,       // a NaN or infinite magnetometer value
    StuckAxis,       // one sensor axis does not move while the sensor is rotated
    Planar,          // all points in a plane: a sphere or ellipsoid is undetermined
    NotPlanar,       // a circle fit was asked for data that are not a planar rotation
    AxisTilted,      // the planar rotation is not about a sensor axis, so the centre is biased
    IllConditioned,  // the fit ran, but its offset is not determined by the data
    NotEllipsoid,    // the algebraic fit is a hyperboloid or otherwise not a closed surface
    BadModel,        // an unknown model name (from a record or the command line)
  };
  CalibrationError(Code code, const std::string& message) : std::runtime_error(message), code_(code) {}
  Code code() const { return code_; }

 private:
  Code code_;
};

std::string_view error_code_key(CalibrationError::Code code);  // "too-few-samples", "planar", ...

}  // namespace lodestone
