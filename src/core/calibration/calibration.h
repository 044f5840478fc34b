// A magnetometer calibration as the rest of Lodestone uses it: hard-iron offset V, symmetric soft-iron
// correction matrix and field strength, so that matrix * (raw - V) lies on a sphere of radius field_ut.
#pragma once

#include <array>
#include <optional>
#include <string_view>

#include <Eigen/Core>

#include "field/field_components.h"

namespace lodestone {

using Mat3 = Eigen::Matrix3d;

// Which surface the fit put through the raw samples. The algebraic parameter counts (3, 4, 7, 10)
// follow NXP AN4246 / MotionCal's naming of the 4-, 7- and 10-element solvers (notes A3).
enum class CalibrationModel {
  Circle,         // planar rotation about one sensor axis: in-plane offset and radius (3 parameters)
  Sphere,         // hard iron only: offset and field strength (4)
  AxisEllipsoid,  // offset and a diagonal soft-iron matrix (7)
  Ellipsoid,      // offset and a full symmetric soft-iron matrix (10, Li & Griffiths 2004)
};

std::string_view model_key(CalibrationModel m);      // "circle", "sphere", "axis-ellipsoid", "ellipsoid"
std::optional<CalibrationModel> model_from_key(std::string_view key);
int algebraic_parameters(CalibrationModel m);         // 3, 4, 7, 10
bool has_soft_iron(CalibrationModel m);               // the two ellipsoids

struct Calibration {
  CalibrationModel model = CalibrationModel::Sphere;
  Vec3 offset = Vec3::Zero();             // hard-iron offset V, uT, sensor frame
  Mat3 matrix = Mat3::Identity();         // soft-iron correction W^-1, symmetric, det 1 (identity without soft iron)
  double field_ut = 0.0;                  // radius of the corrected sphere (the in-plane radius for a circle)
  // A planar rotation cannot see the offset along its rotation axis; that component is 0 and false here.
  std::array<bool, 3> offset_known = {true, true, true};
};

}  // namespace lodestone
