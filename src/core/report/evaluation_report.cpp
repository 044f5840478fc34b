// Building the report: Tables IX and X per site, Table XI and the route profile per walk.
#include "report/evaluation_report.h"

#include <memory>
#include <set>
#include <stdexcept>

#include "tracking/track_run.h"
#include "tracking/tracking_map.h"

namespace lodestone {

std::string_view estimate_method_key(EstimateMethod m) {
  switch (m) {
    case EstimateMethod::WeightedMean: return "mean";
    case EstimateMethod::Map: return "map";
    case EstimateMethod::KBest: return "kbest";
  }
  return "mean";
}

namespace {

FeasibilityTable feasibility(const FingerprintDb& db, const ReportSettings& s, bool room_known,
                             const std::function<void(const std::string&)>& step) {
  FeasibilityTable t;
  t.room_known = room_known;
  for (ComponentSet set : kAllComponentSets) {
    const auto i = static_cast<size_t>(component_set_index(set));
    step(std::string(room_known ? "Table X " : "Table IX ") + std::string(component_set_key(set)));
    LocalizerParams p;
    p.model.components = set;
    p.model.sigma_ut = s.sigma_ut;
    p.method = s.method;
    try {
      t.columns[i] = evaluate_fingerprints(db, p, s.protocol, room_known);
    } catch (const std::invalid_argument& e) {
      t.errors[i] = e.what();
    }
  }
  return t;
}

// The walk's own odometry when its IMU shows steps, else odometry simulated from its ground truth
// (labelled so; the same choice as `lodestone-cli track` without --odometry).
RouteTracking track_route(const Walk& walk, const TrackingMap& map) {
  Odometry odo;
  std::string source = "truth-noise";
  std::size_t with_accel = 0;
  for (const RawSample& s : walk.samples) with_accel += s.accel ? 1 : 0;
  if (!walk.samples.empty() && 2 * with_accel >= walk.samples.size()) {
    try {
      odo = pdr_odometry(walk, OdometryParams{});
      if (odo.steps_detected > 0) source = "pdr";
    } catch (const std::invalid_argument&) {
      // no heading: simulated odometry below
    }
  }
  if (source != "pdr") odo = truth_noise_odometry(walk, OdometryParams{});
  const TrackResult r = track_walk(walk, odo, map, TrackOptions{});
  RouteTracking t;
  t.tracking.summary = r.summary;
  t.dead_reckoning.summary = r.dead_reckoning;
  t.odometry = source;
  t.map = map.description;
  t.lost_events = r.lost_events;
  t.converged_s = r.converged_s;
  return t;
}

}  // namespace

EvaluationReport build_evaluation_report(const Project& project, const ReportSettings& settings,
                                         const ReportProgress& progress) {
  if (!(settings.sigma_ut > 0)) throw std::invalid_argument("sigma must be positive");
  std::vector<size_t> chosen;
  for (size_t i = 0; i < project.sites.size(); ++i) {
    const SiteData& sd = project.sites[i];
    if (settings.site ? sd.site.name == *settings.site : !sd.fingerprints.empty()) chosen.push_back(i);
  }
  if (settings.site && chosen.empty()) throw std::invalid_argument("the project has no site named " + *settings.site);
  if (chosen.empty()) throw std::invalid_argument("no site of the project has fingerprints");
  if (settings.site && project.sites[chosen.front()].fingerprints.empty())
    throw std::invalid_argument("site " + *settings.site + " has no fingerprints");

  size_t total = 0;
  for (size_t i : chosen) total += 6 + (settings.routes ? 1 : 0) * project.sites[i].walks.size();
  size_t done = 0;
  EvaluationReport rep;
  rep.project_name = project.name;
  rep.settings = settings;
  for (size_t i : chosen) {
    const SiteData& sd = project.sites[i];
    auto step = [&](const std::string& what) {
      if (progress) progress(done, total, sd.site.name + ": " + what);
      ++done;
    };
    const FingerprintDb db(sd.fingerprints, sd.site);
    SiteReport sr;
    sr.site_index = i;
    sr.name = sd.site.name;
    sr.fingerprints = db.size();
    sr.tilt = db.has_tilt();
    std::set<int> rooms;
    for (size_t k = 0; k < db.size(); ++k)
      if (db.room(k) >= 0) rooms.insert(db.room(k));
    sr.rooms = rooms.size();
    sr.table_ix = feasibility(db, settings, false, step);
    if (sr.rooms >= 2) {
      sr.table_x = feasibility(db, settings, true, step);
    } else {
      sr.table_x_note = sr.rooms == 0 ? "the fingerprints have no rooms" : "one room: Table X equals Table IX";
      done += 3;
    }
    if (settings.routes) {
      // One F map for the tracking of every walk of the site.
      std::unique_ptr<TrackingMap> map;
      std::string map_error;
      if (settings.tracking && !sd.walks.empty()) {
        try {
          TrackMapInput in;
          in.site = sd.site;
          in.fingerprints = sd.fingerprints;
          map = std::make_unique<TrackingMap>(build_tracking_map(in, TrackMapKind::Gp, {Component::F}));
        } catch (const std::exception& e) {
          map_error = std::string("no tracking map: ") + e.what();
        }
      }
      for (const Walk& w : sd.walks) {
        step("route " + w.name);
        RouteTableOptions ro;
        ro.sigma_ut = settings.sigma_ut;
        ro.method = settings.method;
        ro.every_s = settings.route_every_s;
        RouteProfileOptions po;
        po.max_distance_m = sd.site.grid_cell_m > 0 ? sd.site.grid_cell_m : 1.0;
        po.every_s = settings.route_every_s;
        RouteReport rr{evaluate_route_table(db, w, sd.site, ro), route_profile(db, w, po), std::nullopt, map_error};
        if (map) {
          try {
            rr.tracking = track_route(w, *map);
          } catch (const std::exception& e) {
            rr.tracking_note = e.what();
          }
        }
        sr.routes.push_back(std::move(rr));
      }
    }
    rep.sites.push_back(std::move(sr));
  }
  if (progress) progress(total, total, "done");
  return rep;
}

}  // namespace lodestone
