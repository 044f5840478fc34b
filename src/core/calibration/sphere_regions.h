// A partition of the unit sphere into equal-area regions (default 100, as MotionCal's coverage
// view), built with Leopardi's recursive zonal construction: two polar caps and collars of sectors.
#pragma once

#include <vector>

#include "field/field_components.h"

namespace lodestone {

// Leopardi, "A partition of the unit sphere into regions of equal area and small diameter" (ETNA 25,
// 2006), for S^2: every region has area 4 pi / count exactly, and regions are roughly square, so
// an empty region means the same missing solid angle anywhere on the sphere.
class SphereRegions {
 public:
  explicit SphereRegions(int count = 100);
  int count() const { return count_; }
  // Region of a direction (any length > 0; z is the polar axis). -1 for a zero or non-finite vector.
  int region_of(const Vec3& direction) const;
  // Unit vector at the middle of a region (the pole for the caps).
  Vec3 centre(int region) const;
  // Number of regions in each zone from the north cap down to the south cap (1, ..., 1).
  const std::vector<int>& zone_sizes() const { return zone_sizes_; }

 private:
  int count_;
  std::vector<int> zone_sizes_;
  std::vector<int> zone_first_;      // index of the first region of each zone
  std::vector<double> zone_top_z_;   // z of each zone's upper boundary (1 for the north cap)
  std::vector<double> zone_bottom_z_;
};

}  // namespace lodestone
