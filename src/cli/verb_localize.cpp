// `localize --db PROJECT --walk WALK`: route estimation (the paper's Table XI): every sample (or one
// per --every seconds) of a walk located against a fingerprint database.
#include <fstream>
#include <iostream>

#include "cli_inputs.h"
#include "cli_tables.h"
#include "io/csv_writer.h"
#include "verbs.h"

namespace lodestone::cli {

namespace {

// One evaluation over all the walks, their points pooled.
EvaluationResult evaluate_walks(const FingerprintDb& db, const LocalizerParams& p, const std::vector<Walk>& walks,
                                const Site& site, const RouteOptions& o) {
  EvaluationResult pooled;
  pooled.params = p;
  pooled.room_known = o.room_known;
  for (const auto& w : walks) {
    EvaluationResult r = evaluate_route(db, p, w, site, o);
    pooled.errors_m.insert(pooled.errors_m.end(), r.errors_m.begin(), r.errors_m.end());
    pooled.truth.insert(pooled.truth.end(), r.truth.begin(), r.truth.end());
    pooled.estimates.insert(pooled.estimates.end(), r.estimates.begin(), r.estimates.end());
    pooled.room_correct.insert(pooled.room_correct.end(), r.room_correct.begin(), r.room_correct.end());
  }
  pooled.summary = summarize_errors(pooled.errors_m, pooled.room_correct.empty() ? nullptr : &pooled.room_correct);
  return pooled;
}

int run(const Args& args) {
  const auto db_path = args.get("db");
  const auto walk_path = args.get("walk");
  if (!db_path || !walk_path) throw UsageError("--db PROJECT and --walk WALK are required");
  const Project project = load_input_project(*db_path);
  const SiteData& sd = select_site(project, args.get("site"));
  const FingerprintDb db(sd.fingerprints, sd.site);
  const std::vector<Walk> walks = load_walks(*walk_path, args.get("columns"), args.get("walk-name"));
  RouteOptions o;
  o.every_s = args.number("every", 0.0);
  if (o.every_s < 0) throw UsageError("--every must not be negative");
  o.room_known = args.flag("room-known");
  const auto only = components_option(args);
  std::vector<ComponentSet> sets = only ? std::vector<ComponentSet>{*only}
                                        : std::vector<ComponentSet>{ComponentSet::F, ComponentSet::HZ, ComponentSet::XYZ};
  std::vector<EvaluationResult> results;
  for (auto set : sets) results.push_back(evaluate_walks(db, localizer_params(args, set), walks, sd.site, o));

  if (const auto track = args.get("track")) {
    std::ofstream out(*track);
    if (!out) throw std::runtime_error("cannot write " + *track);
    const auto& r = results.front();
    write_csv_row(out, {"i", "true_x_m", "true_y_m", "est_x_m", "est_y_m", "error_m"});
    for (size_t i = 0; i < r.errors_m.size(); ++i)
      write_csv_row(out, {std::to_string(i), csv_number(r.truth[i].x), csv_number(r.truth[i].y),
                          csv_number(r.estimates[i].x), csv_number(r.estimates[i].y), csv_number(r.errors_m[i])});
  }
  const double sigma = results.front().params.model.sigma_ut;
  if (args.flag("json")) {
    JsonWriter w;
    w.begin_object();
    w.key("site").value(sd.site.name);
    w.key("fingerprints").value(db.size());
    w.key("walks").begin_array();
    for (const auto& wk : walks) w.value(wk.name);
    w.end_array();
    w.key("room_known").value(o.room_known);
    w.key("sigma_ut").value(sigma);
    w.key("every_s").value(o.every_s);
    write_results(w, only.has_value(), results);
    w.end_object();
    std::cout << w.str() << "\n";
    return 0;
  }
  const std::vector<TableColumn> cols = table_columns(results);
  char caption[512];
  std::snprintf(caption, sizeof caption, "Table XI %s: %zu walk(s) against %zu fingerprints, sigma %.2f uT%s",
                sd.site.name.c_str(), walks.size(), db.size(), sigma, o.room_known ? ", room known" : "");
  print_table(std::cout, caption, cols);
  return 0;
}

Verb localize_verb() {
  VerbSpec s;
  s.name = "localize";
  s.synopsis = "--db PROJECT --walk WALK [options]";
  s.summary = "Estimate a recorded route against a fingerprint database (the paper's Table XI).";
  s.options = {{"db", "PROJECT", "fingerprint database: a .lodestone project or fingerprint CSV"},
               {"walk", "WALK", "a walk: .lodestone, ILC path .txt or floor folder, or walk CSV"}};
  for (auto& o : localizer_options()) s.options.push_back(o);
  s.options.push_back({"every", "SECONDS", "one query per interval (default: every sample)"});
  s.options.push_back({"room-known", "", "compare only with fingerprints of the true room"});
  s.options.push_back({"columns", "MAP", "column map for walk CSVs, e.g. t=t_s,mx=mx_uT,..."});
  s.options.push_back({"walk-name", "NAME", "only the walk of that name"});
  s.options.push_back({"site", "NAME", "site of the database project"});
  s.options.push_back({"track", "FILE", "write the true and estimated positions (first set) as CSV"});
  s.options.push_back({"json", "", "print one JSON object"});
  return {s, run, 60};
}

const bool registered = register_verb(localize_verb());
}  // namespace

}  // namespace lodestone::cli
