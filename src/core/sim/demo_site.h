// The built-in demo site: a synthetic house of about 14 x 16 m that behaves like the paper's
// suburban house (Sec. II-B, Tables VII-VIII): Earth field 48.7 uT at 66.4 deg inclination,
// distortions from steel modelled as magnetic dipoles (a stove, beams, radiators, speakers), grid
// fingerprints at 1 m with 0.5 uT sensor noise (Table III), an outdoor strip, walks through it, and
// a re-survey of the house a month later after one steel cabinet was moved (for change detection).
// Everything is deterministic from the seed.
#pragma once

#include <cstdint>
#include <vector>

#include "survey/project.h"

namespace lodestone {

struct Dipole {
  Point2 position;
  double height_m = 0.0;     // below (negative) or above the sensor plane
  Vec3 moment;               // A m^2, world frame (x east-ish = site x, y = site y, z up)
};

// The true field of the synthetic building at any point, in the world frame (z up), uT.
class DemoField {
 public:
  explicit DemoField(std::uint64_t seed = 1);
  Vec3 field_at(const Point2& p) const;   // world frame, at sensor height
  const std::vector<Dipole>& dipoles() const { return dipoles_; }
  static Vec3 earth_field();              // 48.7 uT, inclination 66.4 deg, declination 0 deg 19'

 private:
  std::vector<Dipole> dipoles_;
};

struct DemoOptions {
  std::uint64_t seed = 1;
  double cell_m = 1.0;          // paper: 1 m spacing
  int samples_per_cell = 200;   // paper: 200 samples per static measurement
  double noise_ut = 0.5;        // Table III: sensor std about 0.5 uT
  bool keep_raw_samples = true;
  int walk_count = 2;
  double walk_rate_hz = 10.0;
};

// The house site (rooms, obstacles, a rendered floor plan image as PNG bytes are left to the
// caller: plan.width_px/height_px/metres_per_pixel are set, image empty) with grid fingerprints,
// a second site "Street" with the outdoor strip (Table VIII) and a third, "House (re-survey)"
// (make_demo_resurvey).
Project make_demo_project(const DemoOptions& options = {});
// Only the house site.
SiteData make_demo_house(const DemoOptions& options = {});

// The steel cabinet the re-survey finds moved: its footprint before (the kitchen's obstacle) and
// after (in the living room), and the dipole that models it at each place. The house's field
// already holds the cabinet at its old place, so the re-survey's field is the house's minus the
// old dipole plus the new one.
struct DemoCabinetMove {
  Polygon old_rect, new_rect;
  Dipole old_dipole, new_dipole;
};
DemoCabinetMove demo_cabinet_move();

// The house surveyed again a month later on the same grid with new sensor noise and no walks, as
// site "House (re-survey)": with cabinet_moved the cabinet stands at its new place (and the
// obstacles say so); without, nothing changed but the noise (a control for change detection).
SiteData make_demo_resurvey(const DemoOptions& options = {}, bool cabinet_moved = true);
// A walk through the house with waypoints at every turn and accelerometer for tilt compensation.
Walk make_demo_walk(const DemoField& field, const Site& site, std::uint64_t seed, double rate_hz,
                    double noise_ut);

}  // namespace lodestone
