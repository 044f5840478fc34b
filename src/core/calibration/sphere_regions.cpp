// Equal-area sphere partition (Leopardi 2006, dimension 2): cap area 4 pi / N, collars of ideal
// height sqrt(4 pi / N), region counts rounded with the error carried to the next collar.
#include "calibration/sphere_regions.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace lodestone {

namespace {
// Colatitude of a polar cap of `regions` regions out of `count` (cap area 2 pi (1 - cos theta)).
double cap_z(double regions, int count) { return 1.0 - 2.0 * regions / count; }
}  // namespace

SphereRegions::SphereRegions(int count) : count_(std::max(count, 2)) {
  constexpr double pi = std::numbers::pi;
  if (count_ == 2) {
    zone_sizes_ = {1, 1};
  } else {
    const double area = 4.0 * pi / count_;
    const double cap = std::acos(cap_z(1, count_));
    const double ideal_height = std::sqrt(area);
    const int collars = std::max(1, static_cast<int>(std::lround((pi - 2.0 * cap) / ideal_height)));
    const double height = (pi - 2.0 * cap) / collars;
    zone_sizes_.push_back(1);
    double carry = 0.0;
    for (int i = 0; i < collars; ++i) {
      const double top = cap + i * height, bottom = cap + (i + 1) * height;
      const double ideal = 2.0 * pi * (std::cos(top) - std::cos(bottom)) / area;
      const int n = static_cast<int>(std::lround(ideal + carry));
      carry += ideal - n;
      zone_sizes_.push_back(n);
    }
    zone_sizes_.push_back(1);
  }
  // Exact boundaries: each zone's area is its region count times the region area.
  int before = 0;
  for (int n : zone_sizes_) {
    zone_first_.push_back(before);
    zone_top_z_.push_back(cap_z(before, count_));
    before += n;
    zone_bottom_z_.push_back(cap_z(before, count_));
  }
  zone_top_z_.front() = 1.0;
  zone_bottom_z_.back() = -1.0;
}

int SphereRegions::region_of(const Vec3& direction) const {
  const double norm = direction.norm();
  if (!(norm > 0) || !std::isfinite(norm)) return -1;
  const double z = direction.z() / norm;
  std::size_t zone = 0;
  while (zone + 1 < zone_sizes_.size() && z < zone_bottom_z_[zone]) ++zone;
  const int n = zone_sizes_[zone];
  if (n == 1) return zone_first_[zone];
  double a = std::atan2(direction.y(), direction.x());
  if (a < 0) a += 2.0 * std::numbers::pi;
  const int k = std::min(static_cast<int>(a / (2.0 * std::numbers::pi) * n), n - 1);
  return zone_first_[zone] + k;
}

Vec3 SphereRegions::centre(int region) const {
  std::size_t zone = 0;
  while (zone + 1 < zone_sizes_.size() && region >= zone_first_[zone + 1]) ++zone;
  const int n = zone_sizes_[zone];
  if (n == 1) return Vec3(0, 0, zone == 0 ? 1.0 : -1.0);
  const double z = 0.5 * (zone_top_z_[zone] + zone_bottom_z_[zone]);  // halves the zone's area
  const double a = (region - zone_first_[zone] + 0.5) * 2.0 * std::numbers::pi / n;
  const double rho = std::sqrt(std::max(0.0, 1.0 - z * z));
  return Vec3(rho * std::cos(a), rho * std::sin(a), z);
}

}  // namespace lodestone
