// Component names, keys and the computation of F, H' and the tilt-compensated Z and H.
#include "field/field_components.h"

#include <limits>

namespace lodestone {

namespace {
constexpr std::array<std::string_view, kComponentCount> kNames = {"X'", "Y'", "Z'", "F", "H'", "Z", "H"};
constexpr std::array<std::string_view, kComponentCount> kKeys = {"x", "y", "z", "f", "hp", "v", "h"};
}  // namespace

std::string_view component_name(Component c) { return kNames[static_cast<int>(c)]; }
std::string_view component_key(Component c) { return kKeys[static_cast<int>(c)]; }

std::optional<Component> component_from_key(std::string_view key) {
  for (int i = 0; i < kComponentCount; ++i)
    if (kKeys[i] == key) return static_cast<Component>(i);
  return std::nullopt;
}

std::string_view component_set_key(ComponentSet s) {
  switch (s) {
    case ComponentSet::F: return "f";
    case ComponentSet::HZ: return "hz";
    case ComponentSet::XYZ: return "xyz";
  }
  return "f";
}

std::optional<ComponentSet> component_set_from_key(std::string_view key) {
  if (key == "f" || key == "1") return ComponentSet::F;
  if (key == "hz" || key == "2") return ComponentSet::HZ;
  if (key == "xyz" || key == "3") return ComponentSet::XYZ;
  return std::nullopt;
}

int component_set_size(ComponentSet s) {
  switch (s) {
    case ComponentSet::F: return 1;
    case ComponentSet::HZ: return 2;
    case ComponentSet::XYZ: return 3;
  }
  return 1;
}

ComponentValues compute_components(const Vec3& mag, const std::optional<Vec3>& accel) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  ComponentValues v{};
  v[0] = mag.x();
  v[1] = mag.y();
  v[2] = mag.z();
  v[3] = mag.norm();
  v[4] = std::hypot(mag.x(), mag.y());
  v[5] = nan;
  v[6] = nan;
  if (accel && accel->allFinite() && accel->norm() > 1e-9) {
    // At rest an accelerometer reads the reaction to gravity, pointing up; down is its negation.
    const Vec3 down = -accel->normalized();
    const double vertical = mag.dot(down);
    v[5] = vertical;
    v[6] = (mag - vertical * down).norm();
  }
  return v;
}

}  // namespace lodestone
