// `changes DB... --walk WALK`: has the field changed since the database was surveyed? A GP map is
// built from the database inputs (as map-test builds it), the walk's readings (or a re-survey's
// fingerprints) are compared with it as standardized residuals, and the readings beyond the
// threshold are grouped into regions.
#include <cmath>
#include <cstdio>
#include <iostream>

#include "cli_inputs.h"
#include "cli_map_inputs.h"
#include "gpmap/change_detection.h"
#include "gpmap/gp_fit.h"
#include "gpmap/gp_map.h"
#include "io/json_writer.h"
#include "verbs.h"

namespace lodestone::cli {

namespace {

struct Compared {
  std::vector<ChangeReading> readings;
  std::string what;   // for the text output: "fingerprints of SITE" or "walk readings"
  bool fingerprints = false;
};

// The readings compared with the map: a project's site's fingerprints (means, with the variance
// of each mean), or the readings of walks with ground truth.
Compared compared_readings(const Args& args, const std::string& path, Component c) {
  const double every = args.number("every", 0.1);
  if (!(every >= 0)) throw UsageError("--every must not be negative");
  const auto span = span_option(args, "walk-span");
  Compared out;
  if (is_project(path) && !args.get("walk-name")) {
    if (args.get("walk-span") || args.get("every"))
      throw UsageError("--walk-span and --every apply to walks; " + path + " is compared by its fingerprints");
    const Project p = load_input_project(path);
    if (p.sites.empty()) throw std::invalid_argument(path + " has no site");
    const auto name = args.get("walk-site");
    const SiteData& sd = name ? select_site(p, name) : p.sites.back();
    out.readings = change_readings_from_fingerprints(sd.fingerprints, c);
    out.what = "fingerprints of " + sd.site.name;
    out.fingerprints = true;
    return out;
  }
  if (args.get("walk-site")) throw UsageError("--walk-site needs a project (or fingerprint CSV) as --walk");
  for (const Walk& w : load_walks(path, args.get("columns"), args.get("walk-name"))) {
    const auto part = change_readings_from_walk(walk_span(w, span), c, every);
    out.readings.insert(out.readings.end(), part.begin(), part.end());
  }
  out.what = "walk readings";
  return out;
}

int run(const Args& args) {
  const auto walk_path = args.get("walk");
  if (!walk_path) throw UsageError("--walk WALK is required");
  const Component c = map_component(args.get_or("component", "F"));
  ChangeOptions opt;
  opt.threshold_z = args.number("threshold", 3.0);
  if (!(opt.threshold_z > 0)) throw UsageError("--threshold must be a positive z");
  opt.remove_offset = !args.flag("keep-offset");

  const GpInput db = database_input(args, c, span_option(args, "db-span"));
  const Compared cmp = compared_readings(args, *walk_path, c);
  // The minimum drops regions of a lone flagged reading: a glitch of one walk sample. A fingerprint
  // is already the mean of many samples, and a 1 m grid sees a small object in one cell, so for
  // fingerprints one flagged reading is a region.
  const double min_readings = args.number("min-readings", cmp.fingerprints ? kMinRegionReadingsFingerprints : kMinRegionReadingsWalk);
  if (!(min_readings >= 1) || min_readings != static_cast<int>(min_readings))
    throw UsageError("--min-readings must be a positive integer");
  opt.min_readings = static_cast<int>(min_readings);
  const GpFit fit = fit_gp(db);
  const GpFieldMap map(db, fit.hyper);
  const ChangeResult r = detect_changes(map, cmp.readings, opt);
  int flagged = 0;
  for (double z : r.z) flagged += std::abs(z) > opt.threshold_z ? 1 : 0;
  const std::string comp_name = map_component_name(c);

  if (args.flag("json")) {
    JsonWriter w;
    w.begin_object();
    w.key("n").value(r.n);
    w.key("flagged").value(flagged);
    w.key("unmapped").value(r.unmapped);
    w.key("flagged_pct").value(r.flagged_pct);
    w.key("offset_ut").value(r.offset_ut);
    w.key("threshold_z").value(opt.threshold_z);
    w.key("min_readings").value(opt.min_readings);
    w.key("component").value(comp_name);
    w.key("link_m").value(r.link_m);
    w.key("db_readings").value(db.obs.size());
    w.key("hyper");
    write_hyper_json(w, fit.hyper);
    w.key("regions").begin_array();
    for (const ChangeRegion& g : r.regions) {
      w.begin_object();
      w.key("x").value(g.centre.x);
      w.key("y").value(g.centre.y);
      w.key("radius_m").value(g.radius_m);
      w.key("max_abs_z").value(g.max_abs_z);
      w.key("mean_delta_ut").value(g.mean_delta_ut);
      w.key("n").value(g.n);
      w.end_object();
    }
    w.end_array();
    w.end_object();
    std::cout << w.str() << "\n";
    return 0;
  }
  std::printf("changes %s: %d %s against a map of %zu readings\n", comp_name.c_str(), r.n, cmp.what.c_str(),
              db.obs.size());
  std::printf("  %d (%.1f %%) beyond |z| %.1f; offset %.2f uT %s\n", flagged, r.flagged_pct, opt.threshold_z,
              r.offset_ut, opt.remove_offset ? "removed" : "kept");
  if (r.unmapped > 0)
    std::printf("  %d more where the map knows little (sd above %.0f %% of its prior): not compared\n", r.unmapped,
                100.0 * opt.mapped_sd_share);
  if (r.regions.empty()) {
    std::printf("  no region of %d or more flagged readings\n", opt.min_readings);
    return 0;
  }
  std::printf("  %zu region%s (flagged readings within %.2f m of each other):\n", r.regions.size(),
              r.regions.size() == 1 ? "" : "s", r.link_m);
  for (const ChangeRegion& g : r.regions)
    std::printf("    x %6.2f  y %6.2f  radius %.2f m  max |z| %5.1f  mean change %+6.2f uT  %d reading%s\n", g.centre.x,
                g.centre.y, g.radius_m, g.max_abs_z, g.mean_delta_ut, g.n, g.n == 1 ? "" : "s");
  return 0;
}

Verb changes_verb() {
  VerbSpec s;
  s.name = "changes";
  s.synopsis = "DB_WALK_OR_PROJECT... --walk WALK [--threshold Z] [--component F|H|Z] [--json]";
  s.summary = "Find where a walk or a re-survey disagrees with the GP map of the database (changed field).";
  s.options = {{"walk", "WALK", "walk (or project: its fingerprints) compared with the map"},
               {"walk-site", "NAME", "with a project --walk: the site whose fingerprints are compared (default: its last site)"},
               {"walk-name", "NAME", "with a project --walk: compare this walk of it instead of fingerprints"},
               {"threshold", "Z", "a reading is flagged when |z| exceeds Z (default 3)"},
               {"min-readings", "N", "regions with fewer flagged readings are dropped (default 2 for walks, 1 for fingerprints)"},
               {"keep-offset", "", "do not remove the walk's median residual (its sensor offset)"},
               {"component", "F|H|Z", "field component (default F; Z and H tilt-compensated)"},
               {"every", "S", "one walk reading every S seconds (default 0.1; 0 = every reading)"},
               {"db-span", "A:B", "use only this fraction of each database walk's duration (default 0:1)"},
               {"walk-span", "A:B", "compare only this fraction of the walk's duration (default 0:1)"},
               {"columns", "MAP", "column map of walk CSV files (see import)"},
               {"site", "NAME", "site of the project database inputs"},
               {"json", "", "print the result as JSON"}};
  s.min_positionals = 1;
  s.max_positionals = -1;
  return {s, run, 77};
}

const bool registered = register_verb(changes_verb());

}  // namespace

}  // namespace lodestone::cli
