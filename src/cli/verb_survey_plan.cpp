// `survey-plan PROJECT`: how much of a site the GP map already knows, and where to measure next.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "cli_inputs.h"
#include "cli_map_inputs.h"
#include "gpmap/gp_site_map.h"
#include "gpmap/survey_plan.h"
#include "io/json_writer.h"
#include "verbs.h"

namespace lodestone::cli {

namespace {

// The named site; else the first with fingerprints, else the first (a site still to be surveyed
// has a plan too).
const SiteData& plan_site(const Project& p, const std::optional<std::string>& name) {
  if (name) return select_site(p, name);
  for (const auto& s : p.sites)
    if (!s.fingerprints.empty()) return s;
  if (p.sites.empty()) throw std::invalid_argument("the project has no site");
  return p.sites.front();
}

int run(const Args& args) {
  SurveyPlanOptions opt;
  opt.component = map_component(args.get_or("component", "F"));
  opt.target_sd_ut = args.number("target-sd", opt.target_sd_ut);
  if (!(opt.target_sd_ut > 0) || !std::isfinite(opt.target_sd_ut)) throw UsageError("--target-sd must be a positive uT");
  const double count = args.number("count", opt.count);
  if (!(count >= 1 && count <= 10000) || count != static_cast<int>(count))
    throw UsageError("--count must be an integer from 1 to 10000");
  opt.count = static_cast<int>(count);
  opt.min_separation_m = args.number("min-separation", opt.min_separation_m);
  if (!(opt.min_separation_m >= 0) || !std::isfinite(opt.min_separation_m))
    throw UsageError("--min-separation must be a non-negative number of metres");

  const Project project = load_input_project(args.positionals()[0]);
  const SiteData& sd = plan_site(project, args.get("site"));
  // Too few readings make no map: the plan then spreads the first cells over the site.
  const size_t readings = gp_input_for_site(sd, opt.component).obs.size();
  std::unique_ptr<SiteGpMap> m;
  if (readings >= 3) m = std::make_unique<SiteGpMap>(build_site_gp_map(sd, opt.component));
  const SurveyPlan plan = plan_survey(sd, m ? &m->map : nullptr, opt);
  const std::string comp_name = map_component_name(opt.component);

  if (args.flag("json")) {
    JsonWriter w;
    w.begin_object();
    w.key("coverage_pct").value(plan.coverage_pct);
    w.key("cells_measured").value(plan.cells_measured);
    w.key("cells_walkable").value(plan.cells_walkable);
    w.key("target_sd_ut").value(opt.target_sd_ut);
    w.key("component").value(comp_name);
    w.key("site").value(sd.site.name);
    w.key("map_readings").value(readings);
    w.key("hyper");
    if (m)
      write_hyper_json(w, m->fit.hyper);
    else
      w.null();
    w.key("suggestions").begin_array();
    for (const SurveySuggestion& s : plan.suggestions)
      w.begin_object().key("x").value(s.position.x).key("y").value(s.position.y).key("sd_ut").value(s.sd_ut)
          .key("room").value(s.room).end_object();
    w.end_array();
    w.end_object();
    std::cout << w.str() << "\n";
    return 0;
  }
  if (plan.cells_walkable == 0) {
    std::printf("survey-plan %s: no walkable cell (the site has no rooms and no readings)\n", sd.site.name.c_str());
    return 0;
  }
  if (m)
    std::printf("survey-plan %s, %s: %.1f %% of %d walkable cells known to %.2f uT (%d measured)\n",
                sd.site.name.c_str(), comp_name.c_str(), plan.coverage_pct, plan.cells_walkable, opt.target_sd_ut,
                plan.cells_measured);
  else
    std::printf("survey-plan %s, %s: no map yet (%zu readings, a map needs 3); %d walkable cells, %d measured\n",
                sd.site.name.c_str(), comp_name.c_str(), readings, plan.cells_walkable, plan.cells_measured);
  std::printf("  next cells to measure (%s, at least %.1f m apart):\n",
              m ? "largest sd first" : "farthest from the measured ones first", opt.min_separation_m);
  int k = 0;
  for (const SurveySuggestion& s : plan.suggestions) {
    std::printf("  %2d. x %6.2f  y %6.2f", ++k, s.position.x, s.position.y);
    if (std::isfinite(s.sd_ut)) std::printf("  sd %.2f uT", s.sd_ut);
    std::printf("%s%s\n", s.room.empty() ? "" : "  ", s.room.c_str());
  }
  if (plan.suggestions.empty()) std::printf("  none: every walkable cell is measured\n");
  return 0;
}

Verb survey_plan_verb() {
  VerbSpec s;
  s.name = "survey-plan";
  s.synopsis = "PROJECT [--site NAME] [--target-sd UT] [--count N] [--json]";
  s.summary = "How much of a site the GP map knows to a target sd, and the next cells to measure.";
  s.options = {{"site", "NAME", "site of the project (default: the first with fingerprints)"},
               {"target-sd", "UT", "a cell is known when the map's sd of the field there is at most UT (default 1.5)"},
               {"count", "N", "number of cells to suggest (default 5)"},
               {"min-separation", "M", "suggested cells are at least M metres apart (default 1)"},
               {"component", "F|H|Z", "field component of the map (default F; Z and H tilt-compensated)"},
               {"json", "", "print the plan as JSON"}};
  s.min_positionals = s.max_positionals = 1;
  return {s, run, 76};
}

const bool registered = register_verb(survey_plan_verb());

}  // namespace

}  // namespace lodestone::cli
