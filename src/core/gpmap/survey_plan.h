// Where to measure next: how much of a site's walkable area the GP map already knows to a target
// sd, and the next grid cells to measure, those the map knows least, spread apart so one walk
// covers several gaps. Used by `lodestone-cli survey-plan` and the GUI's survey guidance.
#pragma once

#include <string>
#include <vector>

#include "gpmap/gp_map.h"
#include "survey/project.h"

namespace lodestone {

struct SurveyPlanOptions {
  double target_sd_ut = 1.5;       // a cell is known when the field's predictive sd is at most this
  int count = 5;                   // suggestions wanted
  double min_separation_m = 1.0;   // between any two suggestions
  Component component = Component::F;
};

struct SurveySuggestion {
  Point2 position;                 // centre of the grid cell
  double sd_ut = 0.0;              // the map's predictive sd of the field there now; NaN without a map
  std::string room;                // empty outside every room (a site without rooms)
};

struct SurveyPlan {
  double coverage_pct = 0.0;       // share of the walkable cells known to the target sd (0 without a map)
  int cells_measured = 0;          // walkable cells holding a fingerprint
  int cells_walkable = 0;          // walkable_points of the site at its grid cell size
  std::vector<SurveySuggestion> suggestions;   // best first
};

// map: the site's map of options.component, or null when the site has too few readings for one.
// With a map the suggestions are unmeasured cells chosen by expected gain: the cell with the largest
// sd, then each next one the largest sd once the earlier choices count as measured (so they spread
// by about a length-scale where many cells tie), at least min_separation_m apart; listed by
// descending sd. Without a map coverage is 0
// and the suggestions spread from the measured cells (farthest first), or from the middle of the
// walkable area when none is measured. A site with no walkable cell (no rooms and
// no readings) gives an empty plan. Throws std::invalid_argument for options out of range.
SurveyPlan plan_survey(const SiteData& sd, const GpFieldMap* map, const SurveyPlanOptions& options);

}  // namespace lodestone
