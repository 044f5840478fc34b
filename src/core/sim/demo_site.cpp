// The synthetic demo building. Steel is modelled as point dipoles, B = mu0/4pi (3(m.r)r - m)/r^3;
// the distortion is then scaled so the component standard deviations over the grid match the
// paper's Table VII (indoor, about 5.5 uT) and Table VIII (outdoor street, about 2.5 uT).
#include "sim/demo_site.h"

#include <cmath>
#include <functional>
#include <numbers>
#include <random>

namespace lodestone {

namespace {

constexpr double kMu0Over4Pi = 0.1;  // uT m^3 / (A m^2): 1e-7 T m/A expressed in microtesla

Vec3 dipole_field(const Dipole& d, const Point2& p) {
  const Vec3 r(p.x - d.position.x, p.y - d.position.y, -d.height_m);
  const double len = r.norm();
  const Vec3 u = r / len;
  return kMu0Over4Pi * (3.0 * d.moment.dot(u) * u - d.moment) / (len * len * len);
}

Room rect(const char* name, double x0, double y0, double x1, double y1) {
  return Room{name, {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}};
}

Polygon rect_poly(double x0, double y0, double x1, double y1) { return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}; }

// Scales every dipole moment so the mean of the X, Y, Z distortion standard deviations over the
// points equals target_ut (the field is linear in the moments).
void scale_to_std(std::vector<Dipole>& dipoles, const std::vector<Point2>& points, double target_ut) {
  double acc = 0;
  for (int axis = 0; axis < 3; ++axis) {
    double s = 0, ss = 0;
    for (const auto& p : points) {
      double v = 0;
      for (const auto& d : dipoles) v += dipole_field(d, p)[axis];
      s += v;
      ss += v * v;
    }
    const double n = static_cast<double>(points.size());
    acc += std::sqrt(std::max(0.0, ss / n - (s / n) * (s / n)));
  }
  const double current = acc / 3.0;
  if (current <= 0) return;
  for (auto& d : dipoles) d.moment *= target_ut / current;
}

std::vector<Point2> grid_points(const Site& site) {
  std::vector<Point2> pts;
  Bounds b;
  for (const auto& r : site.rooms)
    for (const auto& p : r.outline) b.extend(p);
  const double c = site.grid_cell_m;
  for (double y = b.min_y + c / 2; y < b.max_y; y += c)
    for (double x = b.min_x + c / 2; x < b.max_x; x += c) {
      const Point2 p{x, y};
      if (site.room_at(p) >= 0 && !site.in_obstacle(p)) pts.push_back(p);
    }
  return pts;
}

Site house_site(double cell_m) {
  Site s;
  s.name = "House";
  s.grid_cell_m = cell_m;
  s.rooms = {rect("Living room", 0, 0, 7, 7),  rect("Dining room", 7, 0, 14, 5), rect("Kitchen", 7, 5, 14, 9),
             rect("Hall", 0, 7, 7, 9),         rect("Bedroom 1", 0, 9, 5, 16),   rect("Bathroom", 5, 9, 8, 12),
             rect("Office", 5, 12, 8, 16),     rect("Bedroom 2", 8, 9, 14, 16)};
  // Built-in cabinets and wardrobes (slashed in the paper's Figure 7).
  s.obstacles = {rect_poly(11, 8, 14, 9), rect_poly(0, 15, 2, 16), rect_poly(12, 15, 14, 16)};
  s.plan.metres_per_pixel = 0.02;
  s.plan.width_px = 700;
  s.plan.height_px = 800;
  s.plan.origin_u_px = 0;
  s.plan.origin_v_px = 800;
  s.geo = GeoReference{51.1775, 4.4166, 0.0};  // near the University of Antwerp
  return s;
}

Site street_site(double cell_m) {
  Site s;
  s.name = "Street";
  s.grid_cell_m = cell_m;
  s.rooms = {rect("Street", 0, 0, 5, 15)};
  s.plan.metres_per_pixel = 0.02;
  s.plan.width_px = 250;
  s.plan.height_px = 750;
  s.plan.origin_v_px = 750;
  return s;
}

RawSample noisy_sample(const Vec3& field_world, double heading_rad, double t, std::mt19937_64& rng,
                       double noise_ut) {
  std::normal_distribution<double> noise(0.0, noise_ut);
  std::normal_distribution<double> accel_noise(0.0, 0.03);
  // Device held level, screen up; its y axis points along heading (angle from site +x).
  const Vec3 fwd(std::cos(heading_rad), std::sin(heading_rad), 0.0);
  const Vec3 right(std::sin(heading_rad), -std::cos(heading_rad), 0.0);
  RawSample s;
  s.t = t;
  s.mag = Vec3(field_world.dot(right) + noise(rng), field_world.dot(fwd) + noise(rng),
               field_world.z() + noise(rng));
  s.accel = Vec3(accel_noise(rng), accel_noise(rng), 9.81 + accel_noise(rng));
  return s;
}

constexpr double kSurveyEpoch = 1767225600.0;   // 2026-01-01 00:00 UTC: a fixed, reproducible survey day
constexpr double kResurveyEpoch = kSurveyEpoch + 30 * 86400.0;   // a month later

std::vector<Fingerprint> survey_grid(const std::function<Vec3(const Point2&)>& field, const Site& site,
                                     const DemoOptions& o, std::mt19937_64& rng, double epoch) {
  std::vector<Fingerprint> fps;
  const double heading = std::numbers::pi / 2;  // the surveyor always faces +y: X' = x, Y' = y
  for (const Point2& p : grid_points(site)) {
    Fingerprint fp;
    fp.position = p;
    fp.room = site.rooms[static_cast<size_t>(site.room_at(p))].name;
    fp.sensor_id = "sim:demo";
    fp.timestamp = epoch + 30.0 * static_cast<double>(fps.size());
    const Vec3 b = field(p);
    for (int k = 0; k < o.samples_per_cell; ++k)
      fp.samples.push_back(noisy_sample(b, heading, fp.timestamp + 0.1 * k, rng, o.noise_ut));
    summarize_samples(fp);
    if (!o.keep_raw_samples) fp.samples.clear();
    fps.push_back(std::move(fp));
  }
  return fps;
}

}  // namespace

Vec3 DemoField::earth_field() {
  const double f = 48.7, inc = 66.4 * std::numbers::pi / 180.0;
  const double dec = (19.0 / 60.0) * std::numbers::pi / 180.0;
  const double h = f * std::cos(inc);
  // Site x east, y north, z up; the field points down in the northern hemisphere.
  return Vec3(h * std::sin(dec), h * std::cos(dec), -f * std::sin(inc));
}

DemoField::DemoField(std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> ux(0.0, 14.0), uy(0.0, 16.0), dir(-1.0, 1.0), mag(0.3, 1.0);
  auto add = [this](double x, double y, double h, Vec3 m) { dipoles_.push_back({{x, y}, h, m}); };
  // Structural steel (slab reinforcement, pipes, the floor below): many randomly oriented sources
  // 2.5-4 m from the sensor plane. Their depth sets the metre-scale correlation that fingerprinting
  // relies on; they are scaled so the grid's component standard deviations match Table VII.
  std::uniform_real_distribution<double> depth(-4.0, -2.5);
  for (int i = 0; i < 120; ++i) {
    Vec3 m(dir(rng), dir(rng), dir(rng));
    add(ux(rng), uy(rng), depth(rng), m.normalized() * mag(rng));
  }
  scale_to_std(dipoles_, grid_points(house_site(1.0)), 5.0);
  // Then the objects of the paper's house at physical strengths (A m^2).
  add(10.5, 5.0, -0.6, Vec3(0, 0, -15));            // the big stove between dining room and kitchen
  for (auto [x, y] : {std::pair{3.0, 0.2}, {10.0, 0.2}, {2.5, 15.8}, {11.0, 15.8}, {0.2, 12.0}})
    add(x, y, -0.7, Vec3(3, 0, -4));                // radiators under the windows
  add(0.6, 3.0, -0.6, Vec3(0, 6, 0));               // speakers in the living room
  add(6.4, 3.0, -0.6, Vec3(0, -6, 0));
  for (double x = 0.5; x < 14.0; x += 1.0) add(x, 8.0, 1.6, Vec3(3, 0, 0));  // a steel beam over the hall
}

Vec3 DemoField::field_at(const Point2& p) const {
  Vec3 b = earth_field();
  for (const auto& d : dipoles_) b += dipole_field(d, p);
  return b;
}

SiteData make_demo_house(const DemoOptions& o) {
  SiteData sd;
  sd.site = house_site(o.cell_m);
  DemoField field(o.seed);
  std::mt19937_64 rng(o.seed * 7919 + 1);
  sd.fingerprints = survey_grid([&field](const Point2& p) { return field.field_at(p); }, sd.site, o, rng, kSurveyEpoch);
  for (int w = 0; w < o.walk_count; ++w) {
    sd.walks.push_back(make_demo_walk(field, sd.site, o.seed + 100 + static_cast<std::uint64_t>(w), o.walk_rate_hz,
                                      o.noise_ut));
    sd.walks.back().name = "Demo walk " + std::to_string(w + 1);
  }
  return sd;
}

DemoCabinetMove demo_cabinet_move() {
  DemoCabinetMove m;
  m.old_rect = rect_poly(11, 8, 14, 9);   // the kitchen's obstacle of house_site()
  m.new_rect = rect_poly(3, 4.55, 4, 5.05);
  // Soft steel takes its moment from the Earth's field: about 5 A m^2 along it, its centre just
  // below the sensor plane (a cabinet standing on the floor, the sensor held at chest height).
  const Vec3 m_earth = 5.0 * DemoField::earth_field().normalized();
  m.old_dipole = {{12.5, 8.5}, -0.4, m_earth};
  m.new_dipole = {{3.5, 4.8}, -0.4, m_earth};
  return m;
}

SiteData make_demo_resurvey(const DemoOptions& o, bool cabinet_moved) {
  SiteData sd;
  sd.site = house_site(o.cell_m);
  sd.site.name = "House (re-survey)";
  const DemoField field(o.seed);
  const DemoCabinetMove move = demo_cabinet_move();
  if (cabinet_moved) {
    for (auto& ob : sd.site.obstacles)
      if (ob == move.old_rect) ob = move.new_rect;
  }
  std::mt19937_64 rng(o.seed * 7919 + 5);
  const auto resurveyed = [&](const Point2& p) -> Vec3 {
    const Vec3 b = field.field_at(p);
    if (!cabinet_moved) return b;
    return b - dipole_field(move.old_dipole, p) + dipole_field(move.new_dipole, p);
  };
  sd.fingerprints = survey_grid(resurveyed, sd.site, o, rng, kResurveyEpoch);
  return sd;
}

Walk make_demo_walk(const DemoField& field, const Site& site, std::uint64_t seed, double rate_hz, double noise_ut) {
  // Two tours through the doors of the house; the seed picks one and jitters the corners.
  static const std::vector<std::vector<Point2>> kTours = {
      {{2, 2}, {5.5, 2}, {5.5, 8}, {9, 8}, {12.5, 6.5}, {12.5, 2.5}, {8.5, 2.5}, {8.5, 7.5}, {3, 8}, {3, 5}},
      {{1, 8}, {3, 8}, {3, 12}, {2.5, 14}, {3.5, 10.5}, {6.5, 8.2}, {6.5, 10.5}, {6.5, 8.2}, {10, 8.2},
       {11, 12}, {9.5, 14}, {10, 8.3}, {6, 8}, {6.5, 14}}};
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> jitter(-0.2, 0.2);
  Walk w;
  w.name = "Demo walk " + std::to_string(seed % 100 + 1);
  w.sensor_id = "sim:demo";
  std::vector<Point2> tour = kTours[seed % kTours.size()];
  for (auto& p : tour) p = {p.x + jitter(rng), p.y + jitter(rng)};
  const double speed = 1.0;  // m/s, a surveyor's walking pace
  const double dt = 1.0 / rate_hz;
  double t = 0.0;
  w.waypoints.push_back({t, tour.front()});
  for (size_t i = 1; i < tour.size(); ++i) {
    const Point2 a = tour[i - 1], b = tour[i];
    const double len = distance(a, b);
    const double heading = std::atan2(b.y - a.y, b.x - a.x);
    const double t_end = t + len / speed;
    for (double ts = w.samples.empty() ? 0.0 : w.samples.back().t + dt; ts < t_end; ts += dt) {
      const double f = (ts - t) / (t_end - t);
      const Point2 p{a.x + f * (b.x - a.x), a.y + f * (b.y - a.y)};
      w.samples.push_back(noisy_sample(field.field_at(p), heading, ts, rng, noise_ut));
    }
    t = t_end;
    w.waypoints.push_back({t, b});
  }
  (void)site;
  return w;
}

Project make_demo_project(const DemoOptions& o) {
  Project p;
  p.name = "Lodestone demo";
  p.sites.push_back(make_demo_house(o));
  // The outdoor street of Table VIII: the Earth field with weak, distant sources (parked cars,
  // a pipe under the road).
  SiteData street;
  street.site = street_site(o.cell_m);
  std::vector<Dipole> sources = {{{-2.5, 3.0}, -0.5, Vec3(40, 10, -30)}, {{7.5, 9.0}, -0.5, Vec3(-30, 20, -40)},
                                 {{2.5, 7.0}, -2.0, Vec3(0, 30, 0)}, {{-3.0, 13.0}, -0.5, Vec3(20, -30, 10)}};
  scale_to_std(sources, grid_points(street.site), 2.5);
  std::mt19937_64 rng(o.seed * 104729 + 3);
  const double epoch = 1767229200.0;
  for (const Point2& pt : grid_points(street.site)) {
    Vec3 b = DemoField::earth_field();
    for (const auto& d : sources) b += dipole_field(d, pt);
    Fingerprint fp;
    fp.position = pt;
    fp.room = "Street";
    fp.sensor_id = "sim:demo";
    fp.timestamp = epoch + 30.0 * static_cast<double>(street.fingerprints.size());
    for (int k = 0; k < o.samples_per_cell; ++k)
      fp.samples.push_back(noisy_sample(b, std::numbers::pi / 2, fp.timestamp + 0.1 * k, rng, o.noise_ut));
    summarize_samples(fp);
    if (!o.keep_raw_samples) fp.samples.clear();
    street.fingerprints.push_back(std::move(fp));
  }
  p.sites.push_back(std::move(street));
  p.sites.push_back(make_demo_resurvey(o));
  return p;
}

}  // namespace lodestone
