// A small project that fills every table of the project file (site with plan, room and obstacle,
// fingerprints with samples, walks with poses, waypoints and room labels, a calibration), for the
// project-file fuzzer's template and its seed files. A few KB once stored.
#pragma once

#include "survey/project.h"

namespace lodestone::fuzz {

inline Project tiny_project() {
  Project p;
  p.name = "tiny";
  SiteData& s = p.sites.emplace_back();
  s.site.name = "flat";
  // A PNG signature and IHDR only: the project stores plan bytes as they are.
  s.site.plan.image = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n', 0, 0, 0, 13, 'I', 'H', 'D', 'R', 0, 0, 0, 8, 0, 0, 0, 6};
  s.site.plan.width_px = 8;
  s.site.plan.height_px = 6;
  s.site.plan.metres_per_pixel = 0.5;
  s.site.plan.rotation_deg = 90.0;
  s.site.rooms.push_back(Room{"hall", {{0, 0}, {4, 0}, {4, 3}, {0, 3}}});
  s.site.obstacles.push_back({{1, 1}, {2, 1}, {2, 2}});
  s.site.geo = GeoReference{47.0, 8.0, 10.0};
  for (int i = 0; i < 2; ++i) {
    Fingerprint& fp = s.fingerprints.emplace_back();
    fp.position = {1.0 + i, 2.0};
    fp.room = "hall";
    RawSample a;
    a.t = i;
    a.mag = Vec3(20, -5, 44);
    a.accel = Vec3(0, 0, 9.8);
    fp.samples = {a, a};
    summarize_samples(fp);
  }
  Walk& w = s.walks.emplace_back();
  w.name = "loop";
  w.sensor_id = "phone";
  for (int i = 0; i < 3; ++i) {
    RawSample r;
    r.t = 0.1 * i;
    r.mag = Vec3(21, -4, 43);
    r.gyro = Vec3(0, 0, 0.1);
    r.orientation = Eigen::Quaterniond::Identity();
    w.samples.push_back(r);
    w.poses.push_back({0.5 * i, 1.0});
    w.rooms.push_back(i < 2 ? "hall" : "");
  }
  w.waypoints = {{0.0, {0, 1}}, {0.2, {1, 1}}};
  CalibrationRecord& c = p.calibrations.emplace_back();
  c.sensor_id = "phone";
  c.model_key = "sphere";
  c.gaps_pct = 5;
  return p;
}

}  // namespace lodestone::fuzz
