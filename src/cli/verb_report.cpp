// `report PROJECT -o FILE.pdf`: the evaluation report (Tables IX, X and XI, the error CDFs, the
// heatmap, the route maps and the route-vs-fingerprint profiles) as a PDF, and as CSV on request.
#include <fstream>
#include <iostream>

#include <QString>

#include "cli_inputs.h"
#include "cli_tables.h"
#include "heatmap_png.h"
#include "report/report_csv.h"
#include "report_document.h"
#include "verbs.h"

namespace lodestone::cli {

namespace {

void write_file(const std::string& path, void (*writer)(std::ostream&, const EvaluationReport&), const EvaluationReport& rep) {
  std::ofstream out(path, std::ios::binary);
  if (!out) throw std::runtime_error("cannot write " + path);
  writer(out, rep);
  if (!out) throw std::runtime_error("writing " + path + " failed");
}

int run(const Args& args) {
  const auto pdf = args.get("output");
  const auto csv = args.get("csv");
  const auto cdf_csv = args.get("cdf-csv");
  if (!pdf && !csv && !cdf_csv) throw UsageError("give -o FILE.pdf, --csv FILE or --cdf-csv FILE");
  const Project project = load_input_project(args.positionals()[0]);
  ReportSettings st;
  const LocalizerParams lp = localizer_params(args, ComponentSet::F);  // validates --sigma and --method
  st.sigma_ut = lp.model.sigma_ut;
  st.method = lp.method;
  const auto protocol = protocol_from_key(args.get_or("protocol", "loo"));
  if (!protocol) throw UsageError("--protocol must be loo or include-self");
  st.protocol = *protocol;
  st.route_every_s = args.number("every", 0.0);
  if (st.route_every_s < 0) throw UsageError("--every must not be negative");
  st.site = args.get("site");
  st.routes = !args.flag("no-routes");
  const bool quiet = args.flag("quiet");
  const EvaluationReport rep = build_evaluation_report(project, st, [quiet](size_t done, size_t total, const std::string& what) {
    if (!quiet) std::cerr << "[" << done << "/" << total << "] " << what << "\n";
  });
  if (csv) write_file(*csv, write_report_csv, rep);
  if (cdf_csv) write_file(*cdf_csv, write_report_cdf_csv, rep);
  if (pdf) {
    ensure_gui_application();
    QString error;
    if (!report::write_report_pdf(rep, project, QString::fromStdString(*pdf), &error))
      throw std::runtime_error(error.toStdString());
  }
  size_t routes = 0;
  for (const auto& s : rep.sites) routes += s.routes.size();
  std::cout << "report of " << rep.sites.size() << " site(s) and " << routes << " route(s):";
  for (const auto* p : {&pdf, &csv, &cdf_csv})
    if (*p) std::cout << " " << **p;
  std::cout << "\n";
  return 0;
}

Verb report_verb() {
  VerbSpec s;
  s.name = "report";
  s.synopsis = "PROJECT -o FILE.pdf [options]";
  s.summary = "Write the evaluation report (Tables IX-XI, CDFs, heatmap, route maps) as PDF and CSV.";
  s.options = {{"output", "FILE.pdf", "the PDF report (also -o)"},
               {"csv", "FILE", "the tables as CSV, one row per column, settings on every row"},
               {"cdf-csv", "FILE", "the error CDFs as CSV, one row per test point"}};
  for (auto& o : localizer_options())
    if (o.name != "components" && o.name != "k") s.options.push_back(o);
  s.options.push_back({"protocol", "loo|include-self", "Tables IX and X: leave the test point out (default) or keep it"});
  s.options.push_back({"every", "SECONDS", "one route point per interval (default: every sample)"});
  s.options.push_back({"site", "NAME", "only this site (default: every site with fingerprints)"});
  s.options.push_back({"no-routes", "", "leave out Table XI (the sites' walks)"});
  s.options.push_back({"quiet", "", "no progress lines on stderr"});
  s.min_positionals = s.max_positionals = 1;
  return {s, run, 55};
}

const bool registered = register_verb(report_verb());
}  // namespace

}  // namespace lodestone::cli
