// `track WALK --db PROJECT`: a walk followed by the particle filter on the database's map (GP by
// default), from a known start or (--global) an unknown one, scored against its ground truth every
// --every seconds beside dead reckoning alone.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <limits>
#include <numbers>

#include "cli_inputs.h"
#include "cli_map_inputs.h"
#include "cli_odometry.h"
#include "io/csv_writer.h"
#include "io/json_writer.h"
#include "tracking/track_run.h"
#include "verbs.h"

namespace lodestone::cli {

namespace {

std::vector<Component> track_components(const std::string& key) {
  if (key == "f") return {Component::F};
  if (key == "hz") return {Component::H, Component::V};
  if (key == "fhz") return {Component::F, Component::H, Component::V};
  throw UsageError("--components must be f, hz or fhz");
}

std::uint64_t seed_option(const Args& args) {
  const double n = args.number("seed", 1);
  if (n < 0 || n != std::floor(n) || n > 9007199254740992.0) throw UsageError("--seed must be a non-negative integer");
  return static_cast<std::uint64_t>(n);
}

// The samples of `w` (and their odometry steps) within fractions [a, b] of its duration, as
// walk_span keeps them; the first kept step carries no motion (the start).
void keep_span(Walk& w, Odometry& odo, std::pair<double, double> span) {
  if (span.first <= 0 && span.second >= 1) return;
  std::vector<OdometryStep> steps;
  for (std::size_t i : span_indices(w, span)) steps.push_back(steps.empty() ? OdometryStep{} : odo.steps[i]);
  Walk out = walk_span(w, span);
  if (out.samples.empty()) throw UsageError("--span keeps no reading of the walk");
  w = std::move(out);
  odo.steps = std::move(steps);
}

TrackMapInput database(const Args& args, const std::string& db_path) {
  TrackMapInput in;
  in.cell_m = args.number("cell", 0.5);
  if (!(in.cell_m > 0)) throw UsageError("--cell must be a positive number of metres");
  if (is_project(db_path)) {
    if (args.get("db-span")) throw UsageError("--db-span applies to walks given as --db, not to a project");
    const Project project = load_input_project(db_path);
    const SiteData& sd = select_site(project, args.get("site"));
    in.site = sd.site;
    in.fingerprints = sd.fingerprints;
    // As the site's GP map is made: its fingerprints, or its walks when it has too few.
    if (in.fingerprints.size() < 3) in.walks = sd.walks;
    return in;
  }
  const auto span = span_option(args, "db-span");
  for (const Walk& w : load_walks(db_path, args.get("columns"))) in.walks.push_back(walk_span(w, span));
  return in;
}

void write_track_csv(const std::string& path, const TrackResult& r) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error("cannot write " + path);
  write_csv_row(out, {"t_s", "x_m", "y_m", "spread_m", "ellipse_major_m", "ellipse_minor_m", "ellipse_angle_deg",
                      "lost", "true_x_m", "true_y_m", "error_m", "odometry_x_m", "odometry_y_m", "odometry_error_m"});
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const TrackEpoch& e : r.epochs) {
    write_csv_row(out, {csv_number(e.t), csv_number(e.estimate.x), csv_number(e.estimate.y),
                        csv_number(e.estimate.spread_m), csv_number(e.estimate.ellipse_major_m),
                        csv_number(e.estimate.ellipse_minor_m), csv_number(e.estimate.ellipse_angle_rad * 180.0 / std::numbers::pi),
                        e.estimate.lost ? "1" : "0", csv_number(e.truth ? e.truth->x : nan),
                        csv_number(e.truth ? e.truth->y : nan), csv_number(e.error_m), csv_number(e.dead_reckoning.x),
                        csv_number(e.dead_reckoning.y), csv_number(e.dead_reckoning_error_m)});
  }
}

int run(const Args& args) {
  const auto db_path = args.get("db");
  if (!db_path) throw UsageError("--db PROJECT is required (a project, or walks to map)");
  const std::string map_key = args.get_or("map", "gp");
  const auto kind = track_map_from_key(map_key);
  if (!kind) throw UsageError("--map must be gp, cells or idw");
  const std::string comp_key = args.get_or("components", "f");
  const std::vector<Component> comps = track_components(comp_key);
  TrackOptions opt;
  opt.global = args.flag("global");
  opt.every_s = args.number("every", 1.0);
  if (!(opt.every_s > 0)) throw UsageError("--every must be a positive number of seconds");
  opt.filter.seed = seed_option(args);
  const double particles = args.number("particles", opt.global ? 20000 : 2000);
  if (particles < 10 || particles > 1e6 || particles != std::floor(particles))
    throw UsageError("--particles must be a whole number from 10 to 1000000");
  opt.filter.particles = static_cast<int>(particles);

  const std::string& walk_path = args.positionals().front();
  std::vector<Walk> walks = load_walks(walk_path, args.get("columns"), args.get("walk-name"));
  if (walks.size() > 1) {
    std::string names;
    for (const auto& w : walks) names += (names.empty() ? "" : ", ") + w.name;
    throw UsageError(walk_path + " holds " + std::to_string(walks.size()) + " walks; pick one with --walk-name (" + names + ")");
  }
  Walk walk = std::move(walks.front());
  // The walk's own odometry (v, w columns, else steps on its IMU), else simulated from its ground truth.
  std::size_t with_accel = 0;
  for (const RawSample& s : walk.samples) with_accel += s.accel ? 1 : 0;
  const OdometrySource fallback =
      !walk.samples.empty() && 2 * with_accel >= walk.samples.size() ? OdometrySource::Pdr : OdometrySource::TruthNoise;
  const std::string odo_key = args.get_or("odometry", std::string(odometry_source_key(default_odometry_source(walk_path, fallback))));
  auto source = odometry_source_from_key(odo_key);
  if (!source) throw UsageError("--odometry must be columns, pdr or truth-noise");
  OdometryParams op;
  op.seed = opt.filter.seed;
  Odometry odo = walk_odometry(walk_path, walk, *source, op);
  // By default an accelerometer that shows no step (a device carried still, a simulated walk)
  // is no odometry: simulate it from the ground truth instead, and say so.
  if (!args.get("odometry") && *source == OdometrySource::Pdr && odo.steps_detected == 0) {
    source = OdometrySource::TruthNoise;
    odo = walk_odometry(walk_path, walk, *source, op);
    odo.note = "the walk's accelerometer shows no steps; " + odo.note;
  }
  keep_span(walk, odo, span_option(args, "span"));

  const TrackMapInput in = database(args, *db_path);
  std::string fallback_note;
  const TrackingMap map = build_tracking_map(in, *kind, comps, &fallback_note);
  const std::string used_map = fallback_note.empty() ? map_key : "cells";

  const auto t0 = std::chrono::steady_clock::now();
  const TrackResult r = track_walk(walk, odo, map, opt);
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double steps_per_s = elapsed > 0 ? static_cast<double>(walk.samples.size()) / elapsed : 0.0;
  if (const auto track = args.get("track")) write_track_csv(*track, r);

  if (args.flag("json")) {
    JsonWriter w;
    w.begin_object();
    w.key("walk").value(walk.name);
    w.key("n").value(static_cast<double>(r.summary.n));
    w.key("mean_m").value(r.summary.mean_m);
    w.key("median_m").value(r.summary.median_m);
    w.key("p90_m").value(r.summary.p90_m);
    w.key("min_m").value(r.summary.min_m);
    w.key("max_m").value(r.summary.max_m);
    w.key("within_1m_pct").value(r.summary.within_1m_pct);
    w.key("converged_s");
    if (r.converged_s) {
      w.value(*r.converged_s);
    } else {
      w.null();
    }
    w.key("lost_events").value(r.lost_events);
    w.key("particles").value(r.particles);
    w.key("steps_per_s").value(steps_per_s);
    w.key("odometry_mean_m").value(r.dead_reckoning.n > 0 ? r.dead_reckoning.mean_m : std::numeric_limits<double>::quiet_NaN());
    w.key("odometry_median_m").value(r.dead_reckoning.n > 0 ? r.dead_reckoning.median_m : std::numeric_limits<double>::quiet_NaN());
    w.key("odometry").value(odometry_source_key(*source));
    w.key("odometry_note").value(odo.note);
    w.key("map").value(used_map);
    w.key("map_description").value(map.description);
    w.key("map_note").value(fallback_note);
    w.key("components").value(comp_key);
    w.key("seed").value(static_cast<double>(opt.filter.seed));
    w.key("global").value(opt.global);
    w.key("every_s").value(opt.every_s);
    w.key("update_distance_m").value(r.update_distance_m);
    w.key("filter_updates").value(static_cast<double>(r.filter_updates));
    w.key("walkable_area_m2").value(map.walkable_area_m2());
    w.end_object();
    std::cout << w.str() << "\n";
    return 0;
  }
  std::printf("Tracking %s: %zu readings, %s start, %d particles, odometry %s, map %s\n", walk.name.c_str(),
              walk.samples.size(), opt.global ? "unknown" : "known", r.particles,
              std::string(odometry_source_key(*source)).c_str(), map.description.c_str());
  if (!fallback_note.empty()) std::printf("  %s\n", fallback_note.c_str());
  std::printf("  %lld readings weighed, one independent reading per %.2f m of travel; %d lost event%s\n",
              r.filter_updates, r.update_distance_m, r.lost_events, r.lost_events == 1 ? "" : "s");
  std::printf("                  tracking  odometry\n");
  const auto row = [&](const char* name, double a, double b) { std::printf("  %-14s %9.2f %9.2f\n", name, a, b); };
  row("mean [m]", r.summary.mean_m, r.dead_reckoning.mean_m);
  row("median [m]", r.summary.median_m, r.dead_reckoning.median_m);
  row("p90 [m]", r.summary.p90_m, r.dead_reckoning.p90_m);
  row("max [m]", r.summary.max_m, r.dead_reckoning.max_m);
  row("< 1 m [%]", r.summary.within_1m_pct, r.dead_reckoning.within_1m_pct);
  std::printf("  n %zu epochs every %g s; converged %s\n", static_cast<std::size_t>(r.summary.n), opt.every_s,
              r.converged_s ? (std::to_string(static_cast<int>(std::lround(*r.converged_s))) + " s after the start").c_str()
                            : "never (error under 1 m with spread under 1 m to the end)");
  return 0;
}

Verb track_verb() {
  VerbSpec s;
  s.name = "track";
  s.synopsis = "WALK --db PROJECT [--map gp|cells|idw] [--components f|hz|fhz] [--odometry columns|pdr|truth-noise] "
               "[--global] [--particles N] [--seed N] [--every S] [--track FILE] [--json]";
  s.summary = "Track a walk with the particle filter on the database's magnetic map, scored against its ground truth.";
  s.options = {
      {"db", "PROJECT", "the map's database: a project (its --site), or walks with ground truth"},
      {"map", "gp|cells|idw", "the map: Gaussian process (default; cells when it cannot be fitted), cells, or IDW"},
      {"components", "f|hz|fhz", "components weighed: F (default), tilt-compensated H and Z, or all three"},
      {"odometry", "SOURCE", "columns (v, w in the walk CSV), pdr (its IMU), truth-noise (from ground truth)"},
      {"global", "", "unknown start: particles over the whole walkable area"},
      {"particles", "N", "particles (default 2000, with --global 20000)"},
      {"seed", "N", "seed of the filter and of truth-noise odometry (default 1)"},
      {"every", "S", "seconds between scored epochs (default 1)"},
      {"track", "FILE", "write the track (estimate, spread, ellipse, truth, error, odometry) as CSV"},
      {"json", "", "print the result as JSON"},
      {"span", "A:B", "track only this fraction of the walk's duration (default 0:1)"},
      {"db-span", "A:B", "with walks as --db: map only this fraction of each (default 0:1)"},
      {"site", "NAME", "site of the --db project (default: the first with fingerprints)"},
      {"columns", "MAP", "column map of walk CSVs (as import walk-csv)"},
      {"walk-name", "NAME", "the walk to track when WALK holds several"},
      {"cell", "M", "cell size when cells are binned from walks (default 0.5)"}};
  s.min_positionals = s.max_positionals = 1;
  return {s, run, 45};
}

const bool registered = register_verb(track_verb());
}  // namespace

}  // namespace lodestone::cli
