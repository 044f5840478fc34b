#include "gpmap/gp_observations.h"

#include <algorithm>
#include <cmath>
#include <cmath>
#include <string>

#include "gpmap/gp_model.h"

namespace lodestone {

GpInput gp_input_from_fingerprints(const std::vector<Fingerprint>& fps, Component c) {
  GpInput in;
  in.component = c;
  std::vector<double> sds;
  for (size_t i = 0; i < fps.size(); ++i) {
    const Fingerprint& fp = fps[i];
    const double v = value(fp.mean, c);
    if (!std::isfinite(v)) {
      ++in.dropped_no_value;
      continue;
    }
    const double sd = value(fp.stddev, c);
    GpObservation o;
    o.x = fp.position.x;
    o.y = fp.position.y;
    o.value = v;
    if (fp.sample_count >= 2 && std::isfinite(sd)) {
      o.extra_var = sd * sd / fp.sample_count;
      sds.push_back(sd);
    }
    // Captures in time order: a surveyor walks the grid, so neighbouring times are neighbouring cells.
    o.t = fp.timestamp != 0.0 ? fp.timestamp : static_cast<double>(i);
    in.obs.push_back(o);
  }
  if (!sds.empty()) {
    std::nth_element(sds.begin(), sds.begin() + sds.size() / 2, sds.end());
    in.reading_sd_ut = sds[sds.size() / 2];
  }
  return in;
}

GpInput gp_input_from_walks(const std::vector<Walk>& walks, Component c, double every_s) {
  GpInput in;
  in.component = c;
  in.groups = std::max<int>(1, static_cast<int>(walks.size()));
  for (size_t g = 0; g < walks.size(); ++g) {
    const Walk& w = walks[g];
    // One reading per every_s bucket of time (a spacing test would drop every other reading of a
    // stream sampled just under every_s apart).
    long long last_bucket = -1;
    const double t0 = w.samples.empty() ? 0.0 : w.samples.front().t;
    for (size_t i = 0; i < w.samples.size(); ++i) {
      const RawSample& s = w.samples[i];
      const long long bucket = every_s > 0 ? static_cast<long long>(std::floor((s.t - t0) / every_s + 1e-6)) : -2;
      if (every_s > 0 && bucket == last_bucket) continue;
      const auto p = w.position_of_sample(i);
      if (!p) continue;
      const double v = value(s.components(), c);
      if (!std::isfinite(v)) {
        ++in.dropped_no_value;
        continue;
      }
      last_bucket = bucket;
      in.obs.push_back({p->x, p->y, v, 0.0, static_cast<int>(g), s.t});
    }
  }
  return in;
}

void validate_gp_input(const GpInput& in) {
  size_t bad = 0;
  for (const auto& o : in.obs)
    if (!std::isfinite(o.x) || !std::isfinite(o.y) || !std::isfinite(o.value) || !std::isfinite(o.extra_var)) ++bad;
  if (bad > 0)
    throw GpError(std::to_string(bad) + " of " + std::to_string(in.obs.size()) +
                  " readings have a non-finite position or value; a map needs finite ones");
  if (in.obs.size() < 3)
    throw GpError("a Gaussian-process map needs at least 3 readings with " +
                  std::string(component_name(in.component)) + ", got " + std::to_string(in.obs.size()));
  double min_x = in.obs[0].x, max_x = min_x, min_y = in.obs[0].y, max_y = min_y;
  for (const auto& o : in.obs) {
    min_x = std::min(min_x, o.x);
    max_x = std::max(max_x, o.x);
    min_y = std::min(min_y, o.y);
    max_y = std::max(max_y, o.y);
  }
  if (std::max(max_x - min_x, max_y - min_y) < 1e-6)
    throw GpError("all " + std::to_string(in.obs.size()) +
                  " readings are at one point; a map needs readings at different positions");
}

}  // namespace lodestone
