// `build-db WALK_OR_PROJECT... --cell METRES -o PROJECT`: a fingerprint database from walks by
// spatial binning, so a floor walked once (like the real datasets) can be localized against.
#include <filesystem>
#include <iostream>

#include "cli_inputs.h"
#include "fingerprint/db_builder.h"
#include "io/project_file.h"
#include "verbs.h"

namespace lodestone::cli {

namespace {

int run(const Args& args) {
  const auto out = args.get("output");
  if (!out) throw UsageError("-o PROJECT is required");
  // A project is survey data: never replaced by accident (the same rule as import), least of all
  // when -o names one of the inputs.
  if (std::filesystem::exists(*out) && !args.flag("force"))
    throw std::runtime_error(*out + " exists: use --force to replace it, or choose another -o");
  BinningParams bp;
  bp.cell_m = args.number("cell", 1.0);
  bp.min_samples = static_cast<int>(args.number("min-samples", 1));
  if (!(bp.cell_m > 0)) throw UsageError("--cell must be a positive number of metres");
  std::vector<Walk> walks;
  SiteData sd;
  sd.site.name = args.get_or("site", "");
  for (const auto& input : args.positionals()) {
    // A project lends its site geometry (rooms, plan) to the new database.
    if (std::filesystem::path(input).extension() == ".lodestone" && sd.site.rooms.empty()) {
      const Project p = load_input_project(input);
      if (!p.sites.empty()) {
        const std::string keep = sd.site.name;
        sd.site = p.sites.front().site;
        if (!keep.empty()) sd.site.name = keep;
      }
    }
    for (auto& w : load_walks(input, args.get("columns"))) walks.push_back(std::move(w));
  }
  if (sd.site.name.empty()) sd.site.name = "Binned walks";
  sd.site.grid_cell_m = bp.cell_m;
  std::vector<const Walk*> ptrs;
  for (const auto& w : walks) ptrs.push_back(&w);
  sd.fingerprints = bin_walks(ptrs, sd.site, bp);
  if (sd.fingerprints.empty()) throw std::runtime_error("no walk sample has a ground-truth position");
  if (args.flag("keep-walks")) sd.walks = walks;
  Project project;
  project.name = sd.site.name;
  project.sites.push_back(std::move(sd));
  save_project(project, *out);
  std::cout << "wrote " << *out << ": " << project.sites[0].fingerprints.size() << " fingerprints from "
            << walks.size() << " walk(s), cell " << bp.cell_m << " m\n";
  return 0;
}

Verb build_db_verb() {
  VerbSpec s;
  s.name = "build-db";
  s.synopsis = "WALK_OR_PROJECT... --cell METRES -o PROJECT";
  s.summary = "Bin walks into a fingerprint database (one fingerprint per occupied cell).";
  s.options = {{"cell", "METRES", "cell size (default 1)"},
               {"output", "PROJECT", "project file to write"},
               {"min-samples", "N", "drop cells with fewer samples (default 1)"},
               {"columns", "MAP", "column map for walk CSVs"},
               {"site", "NAME", "name of the new site"},
               {"keep-walks", "", "store the walks in the project too"},
               {"force", "", "replace an existing project file"}};
  s.min_positionals = 1;
  s.max_positionals = -1;
  return {s, run, 40};
}

const bool registered = register_verb(build_db_verb());
}  // namespace

}  // namespace lodestone::cli
