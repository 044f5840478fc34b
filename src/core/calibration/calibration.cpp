// Names of the calibration models and error codes: stable keys for records, the CLI and JSON,
// so that a saved or printed model can be read back.
#include "calibration/calibration.h"

#include "calibration/calibration_error.h"

namespace lodestone {

std::string_view model_key(CalibrationModel m) {
  switch (m) {
    case CalibrationModel::Circle: return "circle";
    case CalibrationModel::Sphere: return "sphere";
    case CalibrationModel::AxisEllipsoid: return "axis-ellipsoid";
    case CalibrationModel::Ellipsoid: return "ellipsoid";
  }
  return "sphere";
}

std::optional<CalibrationModel> model_from_key(std::string_view key) {
  for (auto m : {CalibrationModel::Circle, CalibrationModel::Sphere, CalibrationModel::AxisEllipsoid,
                 CalibrationModel::Ellipsoid})
    if (model_key(m) == key) return m;
  return std::nullopt;
}

int algebraic_parameters(CalibrationModel m) {
  switch (m) {
    case CalibrationModel::Circle: return 3;
    case CalibrationModel::Sphere: return 4;
    case CalibrationModel::AxisEllipsoid: return 7;
    case CalibrationModel::Ellipsoid: return 10;
  }
  return 4;
}

bool has_soft_iron(CalibrationModel m) {
  return m == CalibrationModel::AxisEllipsoid || m == CalibrationModel::Ellipsoid;
}

std::string_view error_code_key(CalibrationError::Code code) {
  using C = CalibrationError::Code;
  switch (code) {
    case C::TooFewSamples: return "too-few-samples";
    case C::NonFinite: return "non-finite";
    case C::StuckAxis: return "stuck-axis";
    case C::Planar: return "planar";
    case C::NotPlanar: return "not-planar";
    case C::AxisTilted: return "axis-tilted";
    case C::IllConditioned: return "ill-conditioned";
    case C::NotEllipsoid: return "not-ellipsoid";
    case C::BadModel: return "bad-model";
  }
  return "unknown";
}

}  // namespace lodestone
