// Capture processing, stability check and survey progress (see capture_statistics.h).
#include "survey/capture_statistics.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "survey/survey_grid.h"

namespace lodestone {

Fingerprint make_capture(std::vector<RawSample> raw, const CalibrationRecord* calibration, const Point2& position,
                         std::string sensor_id, double unix_time) {
  Fingerprint fp;
  fp.position = position;
  fp.timestamp = unix_time;
  fp.sensor_id = std::move(sensor_id);
  fp.samples = std::move(raw);
  if (calibration) {
    // Summarise the corrected copy, then keep the raw samples in the fingerprint.
    Fingerprint corrected;
    corrected.samples = fp.samples;
    for (RawSample& s : corrected.samples) s.mag -= calibration->offset;
    summarize_samples(corrected);
    fp.mean = corrected.mean;
    fp.stddev = corrected.stddev;
    fp.sample_count = corrected.sample_count;
  } else {
    summarize_samples(fp);
  }
  return fp;
}

const CalibrationRecord* calibration_in_force(const Project& project, const Fingerprint& fp) {
  const CalibrationRecord* best = nullptr;
  for (const CalibrationRecord& c : project.calibrations) {
    if (c.sensor_id != fp.sensor_id || c.date > fp.timestamp) continue;
    if (!best || c.date >= best->date) best = &c;
  }
  return best;
}

StabilityResult check_stability(const Fingerprint& fp, const StabilityParams& params) {
  StabilityResult r;
  bool any = false;
  for (Component c : {Component::Xs, Component::Ys, Component::Zs, Component::F, Component::V, Component::H}) {
    const double sd = value(fp.stddev, c);
    if (!std::isfinite(sd)) continue;
    if (!any || sd > r.worst_sd_ut) {
      r.worst = c;
      r.worst_sd_ut = sd;
    }
    any = true;
  }
  r.stable = any && fp.sample_count > 0 && r.worst_sd_ut <= params.max_sd_ut;
  return r;
}

std::optional<double> SurveyProgress::seconds_left() const {
  if (!seconds_per_cell) return std::nullopt;
  return *seconds_per_cell * std::max(0, total - done);
}

SurveyProgress survey_progress(const SiteData& sd, const StabilityParams& params) {
  SurveyProgress p;
  const std::vector<CellIndex> cells = reachable_cells(sd);
  p.total = static_cast<int>(cells.size());
  const std::set<CellIndex> reachable(cells.begin(), cells.end());
  std::set<CellIndex> done, warned;
  std::vector<double> times;
  for (const Fingerprint& fp : sd.fingerprints) {
    const CellIndex cell = cell_index_of(sd.site, fp.position);
    if (!reachable.count(cell)) continue;
    done.insert(cell);
    // The last fingerprint of a cell decides (a re-capture replaces a warned one).
    if (check_stability(fp, params).stable) warned.erase(cell); else warned.insert(cell);
    if (fp.timestamp > 0.0) times.push_back(fp.timestamp);
  }
  p.done = static_cast<int>(done.size());
  p.warned = static_cast<int>(warned.size());
  std::sort(times.begin(), times.end());
  std::vector<double> gaps;
  constexpr double kPause = 600.0;  // a gap this long is a break, not the survey's pace
  for (size_t k = 1; k < times.size(); ++k)
    if (const double g = times[k] - times[k - 1]; g > 0.0 && g <= kPause) gaps.push_back(g);
  if (!gaps.empty()) {
    std::nth_element(gaps.begin(), gaps.begin() + static_cast<long>(gaps.size() / 2), gaps.end());
    p.seconds_per_cell = gaps[gaps.size() / 2];
  }
  return p;
}

}  // namespace lodestone
