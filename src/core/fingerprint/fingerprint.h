// A fingerprint: the averaged field at one surveyed position, with the raw samples behind it.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "field/field_components.h"
#include "field/raw_sample.h"
#include "survey/geometry.h"

namespace lodestone {

struct Fingerprint {
  std::int64_t id = 0;                // project-file row id; 0 before it is stored
  Point2 position;
  std::string room;                   // empty when unknown
  ComponentValues mean{};             // NaN for components that could not be computed
  ComponentValues stddev{};
  int sample_count = 0;
  double timestamp = 0.0;             // Unix seconds of the capture
  std::string sensor_id;
  std::string note;
  std::vector<RawSample> samples;     // what the mean was taken over (may be empty for imports)
};

// Mean and (population) standard deviation of every component over the samples; components that
// are NaN in any sample (no gravity) stay NaN. An empty input gives sample_count 0 and NaN values.
void summarize_samples(Fingerprint& fp);

}  // namespace lodestone
