// The in-memory project: sites with their fingerprints and walks, and sensor calibrations.
// This is what the project file (io/project_file.h) stores and what models wrap.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "fingerprint/fingerprint.h"
#include "survey/site.h"
#include "survey/walk.h"

namespace lodestone {

// A hard-iron (and optionally soft-iron) calibration of one sensor: corrected = matrix * (raw - offset).
struct CalibrationRecord {
  std::int64_t id = 0;
  std::string sensor_id;
  std::string model = "hard-iron";    // "hard-iron" or "hard+soft"
  Vec3 offset = Vec3::Zero();         // uT
  std::array<double, 9> matrix = {1, 0, 0, 0, 1, 0, 0, 0, 1};  // row-major soft-iron matrix
  double field_strength_ut = 0.0;
  double fit_error_pct = 0.0;
  double date = 0.0;                  // Unix seconds
  int sample_count = 0;
};

struct SiteData {
  Site site;
  std::vector<Fingerprint> fingerprints;
  std::vector<Walk> walks;
};

struct Project {
  std::string name;
  std::vector<SiteData> sites;
  std::vector<CalibrationRecord> calibrations;

  SiteData* find_site(const std::string& name);
  const SiteData* find_site(const std::string& name) const;
};

}  // namespace lodestone
