// The evaluation report's content as data, computed once and rendered by any front end (the PDF
// and the Report page in Qt, CSV here): per site the paper's Table IX (room unknown) and Table X
// (room known) with their error CDFs, and per walk of the site Table XI with the Figure 15 profile
// and the walk tracked by the particle filter beside dead reckoning.
// Every number a renderer prints comes from these structs, so the PDF and the CLI cannot disagree.
#pragma once

#include <array>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "fingerprint/route_profile.h"
#include "fingerprint/route_table.h"
#include "survey/project.h"

namespace lodestone {

struct ReportSettings {
  double sigma_ut = 2.0;                                 // paper, Sec. III-A
  Protocol protocol = Protocol::LeaveOneOut;             // the honest default (seed/README.md)
  EstimateMethod method = EstimateMethod::WeightedMean;  // paper, equation (8)
  double route_every_s = 0.0;                            // 0: every route sample
  std::optional<std::string> site;                       // only this site (all sites with fingerprints otherwise)
  bool routes = true;                                    // evaluate the sites' walks as routes (Table XI)
  bool tracking = true;                                  // and track them with the particle filter
};

// Table IX or X of one site: one column per component set, a result or why there is none.
struct FeasibilityTable {
  bool room_known = false;
  std::array<std::optional<EvaluationResult>, 3> columns;  // F, HZ, XYZ
  std::array<std::string, 3> errors;
};

// A walk followed by the particle filter (core/tracking) on the site's F map from its
// fingerprints, from the walk's true start, scored every second beside dead reckoning alone on the
// same epochs. Only the summaries of the two results are set.
struct RouteTracking {
  EvaluationResult tracking;
  EvaluationResult dead_reckoning;
  std::string odometry;       // "pdr" (the walk's IMU) or "truth-noise" (simulated from its ground truth)
  std::string map;            // the map's description
  int lost_events = 0;
  std::optional<double> converged_s;
};

struct RouteReport {
  RouteTable table;      // Table XI
  RouteProfile profile;  // Figure 15
  std::optional<RouteTracking> tracking;
  std::string tracking_note;  // why there is no tracking
};

struct SiteReport {
  size_t site_index = 0;                  // into Project::sites
  std::string name;
  size_t fingerprints = 0;
  size_t rooms = 0;                       // distinct rooms among the fingerprints
  bool tilt = false;                      // H/Z are the tilt-compensated H and Z (else H', Z')
  FeasibilityTable table_ix;
  std::optional<FeasibilityTable> table_x;
  std::string table_x_note;               // why there is no Table X
  std::vector<RouteReport> routes;
};

struct EvaluationReport {
  std::string project_name;
  ReportSettings settings;
  std::vector<SiteReport> sites;
};

// done/total count evaluations (one per table column); what names the one about to start.
using ReportProgress = std::function<void(size_t done, size_t total, const std::string& what)>;

// Throws std::invalid_argument when the named site does not exist or no site has fingerprints.
EvaluationReport build_evaluation_report(const Project& project, const ReportSettings& settings,
                                         const ReportProgress& progress = {});

std::string_view estimate_method_key(EstimateMethod m);  // "mean", "map", "kbest"

}  // namespace lodestone
