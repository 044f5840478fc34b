// `map-test DB... --test WALK`: how well a field map predicts readings it has not seen. The map is
// built from the database inputs (projects' fingerprints, walks' readings), the test walk's
// readings are predicted at their true positions, and every method is scored on the same readings:
// those in a grid cell the database occupies.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <map>

#include "cli_inputs.h"
#include "cli_map_inputs.h"
#include "field/field_raster.h"
#include "gpmap/gp_fit.h"
#include "gpmap/gp_map.h"
#include "io/json_writer.h"
#include "verbs.h"

namespace lodestone::cli {

namespace {

using CellKey = std::pair<long long, long long>;
CellKey cell_of(double x, double y, double cell) {
  return {static_cast<long long>(std::floor(x / cell)), static_cast<long long>(std::floor(y / cell))};
}

struct Scores {
  size_t n = 0;
  double sse = 0, sae = 0;
  size_t inside = 0;
  bool has_sd = false;
};

int run(const Args& args) {
  const auto test_path = args.get("test");
  if (!test_path) throw UsageError("--test WALK is required");
  const std::string method = args.get_or("method", "gp");
  if (method != "cells" && method != "idw" && method != "gp") throw UsageError("--method must be cells, idw or gp");
  const Component c = map_component(args.get_or("component", "F"));
  const double cell = args.number("cell", 0.25);
  if (!(cell > 0)) throw UsageError("--cell must be positive");
  const double every = args.number("every", 1.0);
  if (!(every >= 0)) throw UsageError("--every must not be negative");
  const auto db_span = span_option(args, "db-span");
  const auto test_span = span_option(args, "test-span");

  // The database: fingerprints of projects and readings of walks, one group per input.
  const GpInput in = database_input(args, c, db_span);

  // The database binned at --cell: which cells are occupied (the scored readings) and their means.
  struct CellSum {
    double value = 0, x = 0, y = 0;
    int n = 0;
  };
  std::map<CellKey, CellSum> cells;
  for (const auto& o : in.obs) {
    CellSum& s = cells[cell_of(o.x, o.y, cell)];
    s.value += o.value;
    s.x += o.x;
    s.y += o.y;
    ++s.n;
  }

  std::vector<Walk> tests;
  for (const auto& w : load_walks(*test_path, args.get("columns"))) tests.push_back(walk_span(w, test_span));
  GpInput test = gp_input_from_walks(tests, c, every);
  std::vector<GpObservation> scored;
  for (const auto& o : test.obs)
    if (cells.count(cell_of(o.x, o.y, cell))) scored.push_back(o);

  std::vector<double> mean(scored.size()), sd(scored.size(), std::nan(""));
  GpFit fit;
  int basis = 0;
  if (method == "cells") {
    for (size_t i = 0; i < scored.size(); ++i) {
      const CellSum& s = cells.at(cell_of(scored[i].x, scored[i].y, cell));
      mean[i] = s.value / s.n;
    }
  } else if (method == "idw") {
    std::vector<Fingerprint> fps;
    for (const auto& [k, s] : cells) {
      Fingerprint fp;
      fp.position = {s.x / s.n, s.y / s.n};
      fp.mean.fill(std::nan(""));
      fp.mean[static_cast<int>(c)] = s.value / s.n;
      fps.push_back(fp);
    }
    const RasterParams rp;
    const IdwInterpolator idw(fps, c, rp.idw_power, rp.idw_radius_m);
    for (size_t i = 0; i < scored.size(); ++i) mean[i] = idw.value_at({scored[i].x, scored[i].y});
  } else {
    fit = fit_gp(in);
    const GpFieldMap map(in, fit.hyper);
    basis = map.basis_size();
    std::vector<Point2> pts;
    for (const auto& o : scored) pts.push_back({o.x, o.y});
    const auto pred = map.predict_many(pts);
    for (size_t i = 0; i < scored.size(); ++i) {
      mean[i] = pred[i].mean_ut;
      sd[i] = map.reading_sd(pred[i]);
    }
  }

  Scores s;
  for (size_t i = 0; i < scored.size(); ++i) {
    if (!std::isfinite(mean[i])) continue;   // IDW: no cell within its radius
    const double e = scored[i].value - mean[i];
    ++s.n;
    s.sse += e * e;
    s.sae += std::abs(e);
    if (std::isfinite(sd[i])) {
      s.has_sd = true;
      if (std::abs(e) <= 1.959964 * sd[i]) ++s.inside;
    }
  }
  const double nd = static_cast<double>(s.n);
  const double rmse = s.n ? std::sqrt(s.sse / nd) : std::nan("");
  const double mae = s.n ? s.sae / nd : std::nan("");
  const double coverage = s.has_sd && s.n ? 100.0 * static_cast<double>(s.inside) / nd : std::nan("");
  const std::string comp_name = map_component_name(c);

  if (args.flag("json")) {
    JsonWriter w;
    w.begin_object();
    w.key("n").value(s.n);
    w.key("rmse_ut").value(rmse);
    w.key("mae_ut").value(mae);
    w.key("coverage95_pct").value(coverage);
    w.key("method").value(method);
    w.key("component").value(comp_name);
    w.key("cell_m").value(cell);
    w.key("every_s").value(every);
    w.key("db_readings").value(in.obs.size());
    w.key("test_readings").value(test.obs.size());
    if (method == "gp") {
      w.key("hyper");
      write_hyper_json(w, fit.hyper);
      w.key("cv_points").value(fit.cv_points);
      w.key("cv_rmse_ut").value(fit.cv_rmse_ut);
      w.key("basis_size").value(basis);
    }
    w.end_object();
    std::cout << w.str() << "\n";
    return 0;
  }
  std::printf("map-test %s, %s: %zu of %zu test readings scored (in a %.2f m cell of the %zu database readings)\n",
              method.c_str(), comp_name.c_str(), s.n, test.obs.size(), cell, in.obs.size());
  std::printf("  RMSE %.3f uT, MAE %.3f uT", rmse, mae);
  if (s.has_sd) std::printf(", 95 %% interval holds %.1f %%", coverage);
  std::printf("\n");
  if (method == "gp") {
    const GpHyper& h = fit.hyper;
    std::printf("  GP %s: mean %.2f uT, signal sd %.3f uT, length-scale %.3f m, noise sd %.3f uT, calibration sd %.3f uT\n",
                std::string(gp_kernel_key(h.kernel)).c_str(), h.mean_ut, h.signal_sd_ut, h.length_scale_m,
                h.noise_sd_ut, h.calibration_sd_ut);
  }
  return 0;
}

Verb map_test_verb() {
  VerbSpec s;
  s.name = "map-test";
  s.synopsis = "DB_WALK_OR_PROJECT... --test WALK [--method cells|idw|gp] [--component F|H|Z] [--json]";
  s.summary = "Score a field map (cells, IDW or Gaussian process) on readings it has not seen.";
  s.options = {{"test", "WALK", "walk whose readings are predicted at their true positions"},
               {"method", "cells|idw|gp", "map: cell means, inverse-distance interpolation, or GP (default)"},
               {"component", "F|H|Z", "field component (default F; Z and H tilt-compensated)"},
               {"cell", "M", "cell size in m of the database binning that selects the scored readings (default 0.25)"},
               {"every", "S", "one test reading every S seconds (default 1; 0 = every reading)"},
               {"db-span", "A:B", "use only this fraction of each database walk's duration (default 0:1)"},
               {"test-span", "A:B", "score only this fraction of the test walk's duration (default 0:1)"},
               {"columns", "MAP", "column map of walk CSV files (see import)"},
               {"site", "NAME", "site of the project inputs"},
               {"json", "", "print the scores as JSON"}};
  s.min_positionals = 1;
  s.max_positionals = -1;
  return {s, run, 75};
}

const bool registered = register_verb(map_test_verb());

}  // namespace

}  // namespace lodestone::cli
