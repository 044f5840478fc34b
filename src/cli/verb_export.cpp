// `export PROJECT --format csv|json|geojson -o FILE`: the fingerprint database for other tools.
#include <filesystem>
#include <iostream>

#include "cli_inputs.h"
#include "io/db_export.h"
#include "verbs.h"

namespace lodestone::cli {

namespace {

int run(const Args& args) {
  const auto out = args.get("output");
  const auto format = args.get("format");
  if (!out || !format) throw UsageError("--format and -o FILE are required");
  const Project project = load_input_project(args.positionals()[0]);
  const SiteData& sd = select_site(project, args.get("site"));
  const auto fmt = export_format_from_name(*format);
  if (!fmt) throw UsageError("--format must be csv, json or geojson");
  export_site(std::filesystem::path(*out), sd, *fmt);
  std::cout << "wrote " << *out << ": " << sd.fingerprints.size() << " fingerprints of " << sd.site.name << "\n";
  return 0;
}

Verb export_verb() {
  VerbSpec s;
  s.name = "export";
  s.synopsis = "PROJECT --format csv|json|geojson -o FILE";
  s.summary = "Export a site's fingerprint database as CSV, JSON or GeoJSON.";
  s.options = {{"format", "csv|json|geojson", "output format"},
               {"output", "FILE", "file to write"},
               {"site", "NAME", "site of the project (default: the first with fingerprints)"}};
  s.min_positionals = s.max_positionals = 1;
  return {s, run, 30};
}

const bool registered = register_verb(export_verb());
}  // namespace

}  // namespace lodestone::cli
