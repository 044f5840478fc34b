// Site look-up by name.
#include "survey/project.h"

namespace lodestone {

SiteData* Project::find_site(const std::string& site_name) {
  for (auto& s : sites)
    if (s.site.name == site_name) return &s;
  return nullptr;
}

const SiteData* Project::find_site(const std::string& site_name) const {
  for (const auto& s : sites)
    if (s.site.name == site_name) return &s;
  return nullptr;
}

}  // namespace lodestone
