// What a GP map is built from: readings (or fingerprint means) at known positions, one field
// component each, with the time and recording they came from (for cross-validation by segment).
#pragma once

#include <vector>

#include "field/field_components.h"
#include "fingerprint/fingerprint.h"
#include "survey/walk.h"

namespace lodestone {

struct GpObservation {
  double x = 0.0, y = 0.0;   // site metres
  double value = 0.0;        // uT
  double extra_var = 0.0;    // known variance of this value beyond the model's noise (a mean's)
  int group = 0;             // the recording (walk) or survey it came from
  double t = 0.0;            // seconds; orders the readings of one group
};

struct GpInput {
  Component component = Component::F;
  std::vector<GpObservation> obs;
  double reading_sd_ut = 0.0;   // see GpHyper::reading_sd_ut
  int groups = 1;
  int dropped_no_value = 0;     // readings without this component (no tilt for Z and H)
};

// One observation per fingerprint (its mean, with the variance of that mean); the reading noise is
// the median within-capture sd of the fingerprints with at least two samples.
GpInput gp_input_from_fingerprints(const std::vector<Fingerprint>& fps, Component c);
// One observation per reading at its ground-truth position (readings without one are skipped);
// every_s > 0 keeps one reading per that many seconds. Each walk is its own group.
GpInput gp_input_from_walks(const std::vector<Walk>& walks, Component c, double every_s = 0.0);

// Throws GpError when no map can be made: non-finite positions or values, fewer than 3 readings,
// or all readings at one point.
void validate_gp_input(const GpInput& in);

}  // namespace lodestone
