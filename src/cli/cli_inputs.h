// Reading what the verbs take as input: projects (a .lodestone file or a fingerprint CSV), the
// site to work on, and walks in any format the importers know.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "survey/project.h"

namespace lodestone::cli {

// A .lodestone project, or a Lodestone fingerprint CSV wrapped into a one-site project.
Project load_input_project(const std::string& path);
// The named site, or the first site with fingerprints. Throws when there is none.
const SiteData& select_site(const Project& project, const std::optional<std::string>& name);

// Walks from a .lodestone project (all its walks, or the one named), an Indoor Location
// Competition path file (.txt) or floor folder, or a walk CSV (with an optional column map).
std::vector<Walk> load_walks(const std::string& path, const std::optional<std::string>& columns,
                             const std::optional<std::string>& walk_name = std::nullopt);

}  // namespace lodestone::cli

#include "cli_args.h"
#include "fingerprint/localizer.h"

namespace lodestone::cli {
// The options every localizing verb shares: --components, --sigma, --method, --k.
std::vector<OptionSpec> localizer_options();
// Components from --components (nullopt when omitted: the verb then reports all three sets).
std::optional<ComponentSet> components_option(const Args& args);
LocalizerParams localizer_params(const Args& args, ComponentSet set);
}  // namespace lodestone::cli
