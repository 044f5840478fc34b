// `export PROJECT --format csv|json|geojson -o FILE`: the fingerprint database for other tools, or
// with `--grid gp` the site's GP field map (mean and sd) on a regular grid.
#include <filesystem>
#include <iostream>

#include "cli_inputs.h"
#include "gpmap/gp_grid.h"
#include "io/db_export.h"
#include "verbs.h"

namespace lodestone::cli {

namespace {

int run(const Args& args) {
  const auto out = args.get("output");
  const auto format = args.get("format");
  if (!out || !format) throw UsageError("--format and -o FILE are required");
  const auto grid = args.get("grid");
  if (grid && *grid != "gp") throw UsageError("--grid must be gp (the Gaussian-process map)");
  if (!grid && args.get("spacing")) throw UsageError("--spacing needs --grid gp");
  const double spacing = args.number("spacing", 0.5);
  if (!(spacing > 0)) throw UsageError("--spacing must be a positive number of metres");
  const Project project = load_input_project(args.positionals()[0]);
  const SiteData& sd = select_site(project, args.get("site"));
  const auto fmt = export_format_from_name(*format);
  if (!fmt) throw UsageError("--format must be csv, json or geojson (GeoPackage is not supported yet)");
  if (!grid) {
    export_site(std::filesystem::path(*out), sd, *fmt);
    std::cout << "wrote " << *out << ": " << sd.fingerprints.size() << " fingerprints of " << sd.site.name << "\n";
    return 0;
  }
  const FieldGrid g = gp_field_grid(sd, spacing);
  export_grid(std::filesystem::path(*out), sd.site, g, *fmt);
  std::string comps;
  for (const auto& l : g.layers) comps += (comps.empty() ? "" : ", ") + std::string(component_name(l.component));
  std::cout << "wrote " << *out << ": " << g.points.size() << " grid points of " << sd.site.name << " every "
            << spacing << " m, GP mean and sd of " << comps << "\n";
  return 0;
}

Verb export_verb() {
  VerbSpec s;
  s.name = "export";
  s.synopsis = "PROJECT --format csv|json|geojson -o FILE [--grid gp --spacing M]";
  s.summary = "Export a site's fingerprint database, or its GP field map on a grid, as CSV, JSON or GeoJSON.";
  s.options = {{"format", "csv|json|geojson", "output format (GeoPackage is not supported yet)"},
               {"output", "FILE", "file to write"},
               {"site", "NAME", "site of the project (default: the first with fingerprints)"},
               {"grid", "gp", "export the site's Gaussian-process map (mean and sd) on grid points instead"},
               {"spacing", "M", "with --grid: metres between grid points over the walkable area (default 0.5)"}};
  s.min_positionals = s.max_positionals = 1;
  return {s, run, 30};
}

const bool registered = register_verb(export_verb());
}  // namespace

}  // namespace lodestone::cli
