// `import FORMAT INPUT... -o PROJECT`: fingerprint CSVs, walk CSVs and Indoor Location Competition
// floors into a project file (new, or --append to an existing one).
#include <filesystem>
#include <iostream>

#include "cli_inputs.h"
#include "io/fingerprint_csv.h"
#include "io/ilc_import.h"
#include "io/project_file.h"
#include "io/walk_csv.h"
#include "verbs.h"

namespace lodestone::cli {

namespace {

// Adds a site's content to the project, merging into a site of the same name.
void merge_site(Project& project, SiteData&& incoming) {
  if (SiteData* existing = project.find_site(incoming.site.name)) {
    for (auto& f : incoming.fingerprints) existing->fingerprints.push_back(std::move(f));
    for (auto& w : incoming.walks) existing->walks.push_back(std::move(w));
    if (existing->site.rooms.empty()) existing->site.rooms = std::move(incoming.site.rooms);
    return;
  }
  project.sites.push_back(std::move(incoming));
}

int run(const Args& args) {
  const auto out = args.get("output");
  if (!out) throw UsageError("-o PROJECT is required");
  const std::string format = args.positionals()[0];
  const std::vector<std::string> inputs(args.positionals().begin() + 1, args.positionals().end());
  const bool append = args.flag("append");
  if (std::filesystem::exists(*out) && !append && !args.flag("force"))
    throw std::runtime_error(*out + " exists: use --append to add to it or --force to replace it");
  Project project;
  if (append && std::filesystem::exists(*out)) project = load_project(*out);
  if (project.name.empty()) project.name = std::filesystem::path(*out).stem().string();
  size_t fingerprints = 0, walks = 0;
  const auto site_name = args.get("site");
  if (format == "fingerprints-csv") {
    for (const auto& in : inputs)
      for (auto& sf : read_fingerprint_csv(in)) {
        SiteData sd;
        sd.site.name = site_name.value_or(sf.site.empty() ? std::string("Imported") : sf.site);
        fingerprints += sf.fingerprints.size();
        sd.fingerprints = std::move(sf.fingerprints);
        merge_site(project, std::move(sd));
      }
  } else if (format == "walk-csv") {
    SiteData sd;
    sd.site.name = site_name.value_or("Walks");
    for (const auto& in : inputs) {
      WalkCsvOptions o;
      if (const auto cols = args.get("columns")) o.columns = parse_walk_columns(*cols);
      sd.walks.push_back(read_walk_csv(in, o));
      ++walks;
    }
    merge_site(project, std::move(sd));
  } else if (format == "ilc") {
    for (const auto& in : inputs) {
      SiteData sd = import_ilc_floor(in);
      if (site_name) sd.site.name = *site_name;
      walks += sd.walks.size();
      merge_site(project, std::move(sd));
    }
  } else {
    throw UsageError("FORMAT must be fingerprints-csv, walk-csv or ilc, not '" + format + "'");
  }
  save_project(project, *out);
  std::cout << "wrote " << *out << ": " << fingerprints << " fingerprints and " << walks << " walks imported\n";
  return 0;
}

Verb import_verb() {
  VerbSpec s;
  s.name = "import";
  s.synopsis = "FORMAT INPUT... -o PROJECT [options]";
  s.summary = "Import fingerprints-csv, walk-csv or ilc (a floor folder) into a project.";
  s.options = {{"output", "PROJECT", "project file to write"},
               {"columns", "MAP", "walk-csv column map, e.g. t=t_s,x=x_m,y=y_m,mx=mx_uT,my=my_uT,mz=mz_uT"},
               {"site", "NAME", "site to import into (default: from the file, or 'Walks')"},
               {"append", "", "add to an existing project"},
               {"force", "", "replace an existing project"}};
  s.min_positionals = 2;
  s.max_positionals = -1;
  return {s, run, 20};
}

const bool registered = register_verb(import_verb());
}  // namespace

}  // namespace lodestone::cli
