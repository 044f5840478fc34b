#include "gpmap/survey_plan.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <stdexcept>
#include <utility>

#include "gpmap/gp_model.h"
#include "gpmap/gp_site_map.h"

namespace lodestone {

namespace {

using CellKey = std::pair<long long, long long>;

CellKey cell_key(const Site& site, const Point2& p) {
  const double c = site.grid_cell_m;
  return {static_cast<long long>(std::floor((p.x - site.grid_origin.x) / c)),
          static_cast<long long>(std::floor((p.y - site.grid_origin.y) / c))};
}

std::string room_of(const Site& site, const Point2& p) {
  const int r = site.room_at(p);
  return r >= 0 ? site.rooms[static_cast<size_t>(r)].name : std::string();
}

double dist2(const Point2& a, const Point2& b) {
  const double dx = a.x - b.x, dy = a.y - b.y;
  return dx * dx + dy * dy;
}

// Without a map, spread the suggestions: each next cell is the one farthest from everything
// measured or suggested so far, among those at least min_sep from every earlier suggestion.
std::vector<size_t> farthest_first(const std::vector<Point2>& cells, const std::vector<size_t>& candidates,
                                   const std::vector<Point2>& seeds, int count, double min_sep) {
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> d_all(candidates.size(), inf), d_picked(candidates.size(), inf);
  for (size_t k = 0; k < candidates.size(); ++k)
    for (const Point2& s : seeds) d_all[k] = std::min(d_all[k], dist2(cells[candidates[k]], s));
  if (seeds.empty() && !candidates.empty()) {
    // Nothing measured: start in the middle of the walkable area (its centroid), not in a corner.
    Point2 mid{0, 0};
    for (const Point2& c : cells) mid = {mid.x + c.x / static_cast<double>(cells.size()), mid.y + c.y / static_cast<double>(cells.size())};
    for (size_t k = 0; k < candidates.size(); ++k) d_all[k] = -dist2(cells[candidates[k]], mid);
  }
  std::vector<size_t> picked;
  const double sep2 = min_sep * min_sep * (1 - 1e-9);   // cells exactly min_sep apart count as apart
  while (static_cast<int>(picked.size()) < count) {
    size_t best = candidates.size();
    for (size_t k = 0; k < candidates.size(); ++k)
      if (d_picked[k] >= sep2 && (best == candidates.size() || d_all[k] > d_all[best])) best = k;
    if (best == candidates.size()) break;
    picked.push_back(candidates[best]);
    const Point2 p = cells[candidates[best]];
    for (size_t k = 0; k < candidates.size(); ++k) {
      const double d = dist2(cells[candidates[k]], p);
      // The first pick of an unmeasured site scored by closeness to the middle: from now on, distance.
      d_all[k] = picked.size() == 1 && seeds.empty() ? d : std::min(d_all[k], d);
      d_picked[k] = std::min(d_picked[k], d);
    }
    d_picked[best] = -1;   // never again
  }
  return picked;
}

}  // namespace

SurveyPlan plan_survey(const SiteData& sd, const GpFieldMap* map, const SurveyPlanOptions& o) {
  if (!(o.target_sd_ut > 0.0) || !std::isfinite(o.target_sd_ut))
    throw std::invalid_argument("the target sd must be a positive number of uT");
  if (o.count < 0) throw std::invalid_argument("the number of suggestions must not be negative");
  if (!(o.min_separation_m >= 0.0) || !std::isfinite(o.min_separation_m))
    throw std::invalid_argument("the separation of the suggestions must be a non-negative number of metres");
  if (map && map->component() != o.component)
    throw std::invalid_argument("the map is of " + std::string(component_name(map->component())) +
                                ", the plan asks for " + std::string(component_name(o.component)));
  const Site& site = sd.site;
  const std::vector<Point2> cells = site_walkable_points(sd, site.grid_cell_m);
  SurveyPlan plan;
  plan.cells_walkable = static_cast<int>(cells.size());
  if (cells.empty()) return plan;

  std::set<CellKey> measured_keys;
  std::vector<Point2> seeds;
  for (const auto& fp : sd.fingerprints)
    if (std::isfinite(fp.position.x) && std::isfinite(fp.position.y)) {
      measured_keys.insert(cell_key(site, fp.position));
      seeds.push_back(fp.position);
    }
  std::vector<size_t> candidates;
  for (size_t i = 0; i < cells.size(); ++i) {
    if (measured_keys.count(cell_key(site, cells[i])))
      ++plan.cells_measured;
    else
      candidates.push_back(i);
  }

  if (!map) {
    for (size_t i : farthest_first(cells, candidates, seeds, o.count, o.min_separation_m))
      plan.suggestions.push_back({cells[i], std::numeric_limits<double>::quiet_NaN(), room_of(site, cells[i])});
    return plan;
  }

  // The field's sd, not a new reading's: more readings shrink what the map does not know about the
  // field, never the sensor noise a reading adds, so only the field's sd can reach any target.
  const std::vector<GpPrediction> pred = map->predict_many(cells, true);
  int known = 0;
  for (const auto& p : pred) known += p.sd_ut <= o.target_sd_ut ? 1 : 0;
  plan.coverage_pct = 100.0 * known / static_cast<double>(cells.size());

  // Largest sd first: where a measurement teaches the map most. Each pick then counts as measured
  // for the next: the cells around it lose the variance one reading there would remove (the
  // kernel's correlation at their distance, scaled by their own sd), so the next pick is the cell
  // the suggestions so far leave least known, not the neighbour of a cell that ties with it.
  const GpHyper& h = map->hyper();
  const double reading_var = h.reading_noise_var();
  const double prior_var = h.signal_sd_ut * h.signal_sd_ut;
  std::vector<double> var(candidates.size());
  for (size_t k = 0; k < candidates.size(); ++k) var[k] = pred[candidates[k]].sd_ut * pred[candidates[k]].sd_ut;
  std::vector<bool> used(candidates.size(), false);
  const double sep2 = o.min_separation_m * o.min_separation_m * (1 - 1e-9);
  while (static_cast<int>(plan.suggestions.size()) < o.count) {
    size_t best = candidates.size();
    for (size_t k = 0; k < candidates.size(); ++k) {
      if (used[k] || (best < candidates.size() && var[k] <= var[best])) continue;
      const Point2& c = cells[candidates[k]];
      if (std::all_of(plan.suggestions.begin(), plan.suggestions.end(),
                      [&](const SurveySuggestion& s) { return dist2(s.position, c) >= sep2; }))
        best = k;
    }
    if (best == candidates.size()) break;
    used[best] = true;
    const size_t i = candidates[best];
    plan.suggestions.push_back({cells[i], pred[i].sd_ut, room_of(site, cells[i])});
    const double gain = var[best] / (var[best] + reading_var);
    for (size_t k = 0; k < candidates.size(); ++k) {
      if (used[k]) continue;
      const double rho = gp_covariance(h, distance(cells[candidates[k]], cells[i])) / prior_var;
      var[k] *= 1.0 - rho * rho * gain;
    }
  }
  // Listed as the contract says, largest sd first: the spreading chose which cells, not their rank.
  std::stable_sort(plan.suggestions.begin(), plan.suggestions.end(),
                   [](const SurveySuggestion& a, const SurveySuggestion& b) { return a.sd_ut > b.sd_ut; });
  return plan;
}

}  // namespace lodestone
