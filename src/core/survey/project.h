// The in-memory project: sites with their fingerprints and walks, and sensor calibrations.
// This is what the project file (io/project_file.h) stores and what models wrap.
#pragma once

#include <array>
#include <cstdint>
#include <limits>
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
  // The fit's full account (io/project_calibrations.cpp stores it beside the row above; records from
  // files written before it have model_key "" and NaN metrics).
  std::string model_key;              // calibration/calibration.h model_key(): "circle", "sphere", ...
  std::string model_reason;           // why the calibrator chose that model
  double gaps_pct = std::numeric_limits<double>::quiet_NaN();
  double variance_pct = std::numeric_limits<double>::quiet_NaN();
  double wobble_pct = std::numeric_limits<double>::quiet_NaN();
  double residual_rms_ut = std::numeric_limits<double>::quiet_NaN();
  bool accepted = false;              // the acceptance gate's verdict when it was saved
  // A planar rotation cannot see the offset along its rotation axis (0 and false there).
  std::array<bool, 3> offset_known = {true, true, true};
  // The user allowed the soft-iron matrix for compass headings. Localization data never get it:
  // the building's soft iron is the fingerprint (paper Sec. II-A2).
  bool soft_iron_heading_only = false;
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
