// Magnetic field components used across Lodestone: the sensor-frame X', Y', Z', the total F, the
// sensor-frame horizontal H', and (when gravity is known) the tilt-compensated vertical Z and horizontal H.
#pragma once

#include <array>
#include <cmath>
#include <optional>
#include <string>
#include <string_view>

#include <Eigen/Core>

namespace lodestone {

using Vec3 = Eigen::Vector3d;

// Index into a ComponentValues array. Units are microtesla.
enum class Component : int {
  Xs = 0,  // X', sensor frame
  Ys = 1,  // Y', sensor frame
  Zs = 2,  // Z', sensor frame
  F = 3,   // |B|
  Hs = 4,  // H' = sqrt(X'^2 + Y'^2); heading-invariant only when the device is held level
  V = 5,   // Z, tilt-compensated vertical component (B . g_hat, positive down); NaN when gravity unknown
  H = 6,   // H, tilt-compensated horizontal component; NaN when gravity unknown
};
inline constexpr int kComponentCount = 7;

using ComponentValues = std::array<double, kComponentCount>;

std::string_view component_name(Component c);              // "X'", "F", "Z", ...
std::optional<Component> component_from_key(std::string_view key);  // "x","y","z","f","hp","v","h"
std::string_view component_key(Component c);

// The component sets of the paper's equations (3)-(5).
enum class ComponentSet { F, HZ, XYZ };
std::string_view component_set_key(ComponentSet s);       // "f", "hz", "xyz"
std::optional<ComponentSet> component_set_from_key(std::string_view key);
int component_set_size(ComponentSet s);                    // 1, 2, 3

// Computes every component from a magnetometer vector (uT, sensor frame) and, when known, the
// accelerometer (any unit; only its direction is used, it points up when the device is at rest).
ComponentValues compute_components(const Vec3& mag, const std::optional<Vec3>& accel = std::nullopt);

inline double value(const ComponentValues& v, Component c) { return v[static_cast<int>(c)]; }
inline bool has_tilt(const ComponentValues& v) { return std::isfinite(value(v, Component::V)); }

}  // namespace lodestone
