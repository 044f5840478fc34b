// Input dispatch by file type for the CLI verbs.
#include "cli_inputs.h"

#include <filesystem>
#include <stdexcept>

#include "io/fingerprint_csv.h"
#include "io/ilc_import.h"
#include "io/io_error.h"
#include "io/project_file.h"
#include "io/walk_csv.h"

namespace lodestone::cli {

namespace fs = std::filesystem;

namespace {
std::string extension_of(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  for (auto& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}
}  // namespace

Project load_input_project(const std::string& path) {
  if (extension_of(path) == ".csv") {
    Project p;
    p.name = fs::path(path).stem().string();
    for (auto& sf : read_fingerprint_csv(path)) {
      SiteData sd;
      sd.site.name = sf.site;
      sd.fingerprints = std::move(sf.fingerprints);
      p.sites.push_back(std::move(sd));
    }
    return p;
  }
  return load_project(path);
}

const SiteData& select_site(const Project& project, const std::optional<std::string>& name) {
  if (name) {
    if (const SiteData* s = project.find_site(*name)) return *s;
    std::string known;
    for (const auto& s : project.sites) known += (known.empty() ? "" : ", ") + s.site.name;
    throw std::invalid_argument("no site named '" + *name + "' (the project has: " + known + ")");
  }
  for (const auto& s : project.sites)
    if (!s.fingerprints.empty()) return s;
  throw std::invalid_argument("the project has no site with fingerprints");
}

std::vector<Walk> load_walks(const std::string& path, const std::optional<std::string>& columns,
                             const std::optional<std::string>& walk_name) {
  std::vector<Walk> walks;
  const std::string ext = extension_of(path);
  if (fs::is_directory(path)) {
    walks = import_ilc_floor(path).walks;
  } else if (ext == ".txt") {
    walks.push_back(read_ilc_path(path));
  } else if (ext == ".csv") {
    WalkCsvOptions options;
    if (columns) options.columns = parse_walk_columns(*columns);
    walks.push_back(read_walk_csv(path, options));
  } else {
    for (auto& s : load_project(path).sites)
      for (auto& w : s.walks) walks.push_back(std::move(w));
  }
  if (walk_name) {
    std::vector<Walk> named;
    for (auto& w : walks)
      if (w.name == *walk_name) named.push_back(std::move(w));
    if (named.empty()) throw std::invalid_argument("no walk named '" + *walk_name + "' in " + path);
    walks = std::move(named);
  }
  if (walks.empty()) throw std::invalid_argument(path + " holds no walk");
  return walks;
}

}  // namespace lodestone::cli

namespace lodestone::cli {

std::vector<OptionSpec> localizer_options() {
  return {{"components", "f|hz|xyz", "components of Algorithm 1 (default: all three, as Table IX)"},
          {"sigma", "UT", "kernel standard deviation in uT (default 2, the paper's)"},
          {"method", "mean|map|kbest", "estimate: weighted mean (eq. 8, default), best cell, k best"},
          {"k", "N", "number of cells for --method kbest (default 5)"}};
}

std::optional<ComponentSet> components_option(const Args& args) {
  const auto v = args.get("components");
  if (!v) return std::nullopt;
  const auto set = component_set_from_key(*v);
  if (!set) throw UsageError("--components must be f, hz or xyz, not '" + *v + "'");
  return set;
}

LocalizerParams localizer_params(const Args& args, ComponentSet set) {
  LocalizerParams p;
  p.model.components = set;
  p.model.sigma_ut = args.number("sigma", p.model.sigma_ut);
  if (!(p.model.sigma_ut > 0)) throw UsageError("--sigma must be positive");
  const std::string method = args.get_or("method", "mean");
  if (method == "mean")
    p.method = EstimateMethod::WeightedMean;
  else if (method == "map")
    p.method = EstimateMethod::Map;
  else if (method == "kbest")
    p.method = EstimateMethod::KBest;
  else
    throw UsageError("--method must be mean, map or kbest");
  const double k = args.number("k", 5);
  if (k < 1 || k != static_cast<int>(k)) throw UsageError("--k must be a positive integer");
  p.k = static_cast<int>(k);
  return p;
}

}  // namespace lodestone::cli
