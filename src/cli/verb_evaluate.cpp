// `evaluate PROJECT`: the paper's feasibility test (Tables IX and X) on a site's fingerprints.
#include <iostream>

#include "cli_inputs.h"
#include "cli_tables.h"
#include "verbs.h"

namespace lodestone::cli {

namespace {

int run(const Args& args) {
  const Project project = load_input_project(args.positionals()[0]);
  const SiteData& sd = select_site(project, args.get("site"));
  const FingerprintDb db(sd.fingerprints, sd.site);
  const auto protocol_key_text = args.get_or("protocol", "loo");
  const auto protocol = protocol_from_key(protocol_key_text);
  if (!protocol) throw UsageError("--protocol must be loo or include-self");
  const bool room_known = args.flag("room-known");
  const auto only = components_option(args);
  std::vector<ComponentSet> sets = only ? std::vector<ComponentSet>{*only}
                                        : std::vector<ComponentSet>{ComponentSet::F, ComponentSet::HZ, ComponentSet::XYZ};
  std::vector<EvaluationResult> results;
  for (auto set : sets) results.push_back(evaluate_fingerprints(db, localizer_params(args, set), *protocol, room_known));

  const double sigma = results.front().params.model.sigma_ut;
  if (args.flag("json")) {
    JsonWriter w;
    w.begin_object();
    w.key("site").value(sd.site.name);
    w.key("fingerprints").value(db.size());
    w.key("protocol").value(protocol_key(*protocol));
    w.key("room_known").value(room_known);
    w.key("sigma_ut").value(sigma);
    write_results(w, only.has_value(), results);
    w.end_object();
    std::cout << w.str() << "\n";
    return 0;
  }
  const std::vector<TableColumn> cols = table_columns(results);
  char caption[512];
  std::snprintf(caption, sizeof caption, "%s %s: %zu fingerprints, sigma %.2f uT, protocol %s%s",
                room_known ? "Table X" : "Table IX", sd.site.name.c_str(), db.size(), sigma,
                std::string(protocol_key(*protocol)).c_str(), room_known ? ", room known" : "");
  print_table(std::cout, caption, cols);
  return 0;
}

Verb evaluate_verb() {
  VerbSpec s;
  s.name = "evaluate";
  s.synopsis = "PROJECT [options]";
  s.summary = "Locate every fingerprint against the others (the paper's Tables IX and X).";
  s.options = localizer_options();
  s.options.push_back({"protocol", "loo|include-self", "leave the test point out (default) or keep it (the paper's)"});
  s.options.push_back({"room-known", "", "compare only with fingerprints of the same room (Table X)"});
  s.options.push_back({"site", "NAME", "site of the project (default: the first with fingerprints)"});
  s.options.push_back({"json", "", "print one JSON object"});
  s.min_positionals = s.max_positionals = 1;
  return {s, run, 50};
}

const bool registered = register_verb(evaluate_verb());
}  // namespace

}  // namespace lodestone::cli
