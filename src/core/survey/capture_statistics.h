// What the Survey page computes about captures: turning the samples of one static capture into a
// fingerprint (hard-iron calibration applied, raw samples kept), the stability check that flags a
// capture taken while the sensor moved or something interfered, and the survey's progress with an
// estimate of the time left.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "field/field_components.h"
#include "fingerprint/fingerprint.h"
#include "survey/project.h"

namespace lodestone {

// The fingerprint of one static capture at `position`. The mean and standard deviation are taken
// over the samples corrected by `calibration` (hard iron only, raw - offset: the paper keeps the
// building's soft iron as part of the fingerprint, Sec. II-A2); `samples` keeps the raw readings so
// the capture can be re-processed with a later calibration. A null calibration means uncorrected.
Fingerprint make_capture(std::vector<RawSample> raw, const CalibrationRecord* calibration, const Point2& position,
                         std::string sensor_id, double unix_time);

// The calibration that was in force for fingerprint `fp`: the latest calibration of its sensor
// dated at or before the capture (how the project file links the two), or nullptr.
const CalibrationRecord* calibration_in_force(const Project& project, const Fingerprint& fp);

struct StabilityParams {
  // A still sensor shows about 0.5 uT of noise (paper, Table III); three times that on any
  // component means the sensor moved or the field changed during the capture.
  double max_sd_ut = 1.5;
};

struct StabilityResult {
  bool stable = true;
  Component worst = Component::F;  // the component with the largest standard deviation
  double worst_sd_ut = 0.0;
};

// Checks X', Y', Z' and F (and Z, H when gravity was known). A capture without a finite standard
// deviation (no samples) counts as unstable.
StabilityResult check_stability(const Fingerprint& fp, const StabilityParams& params = {});

struct SurveyProgress {
  int total = 0;     // reachable cells (survey_grid.h)
  int done = 0;      // reachable cells holding a fingerprint
  int warned = 0;    // of those, how many failed the stability check
  // Seconds per cell from the pace so far (median gap between consecutive captures, pauses over
  // ten minutes left out), nullopt before two captures.
  std::optional<double> seconds_per_cell;
  std::optional<double> seconds_left() const;
};

SurveyProgress survey_progress(const SiteData& sd, const StabilityParams& params = {});

}  // namespace lodestone
