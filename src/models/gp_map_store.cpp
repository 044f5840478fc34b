// GpMapStore: inputs -> hash -> (memory, project-file cache, or a new fit) -> map.
#include "gp_map_store.h"

#include <cmath>
#include <exception>

#include "gpmap/gp_site_map.h"
#include "project_model.h"

namespace lodestone::models {

GpMapStore::GpMapStore(ProjectModel* project, QObject* parent) : QObject(parent), project_(project) {
  // Site indices name other sites in another project.
  connect(project_, &ProjectModel::projectChanged, this, [this] { entries_.clear(); });
}

std::shared_ptr<const SiteMap> GpMapStore::map(int site, lodestone::Component c, QString* error) {
  const lodestone::SiteData* sd = project_->site(site);
  if (!sd) {
    if (error) *error = tr("No site is open.");
    return nullptr;
  }
  // Hashing the inputs is linear in the readings and far cheaper than a map: every call checks
  // them, so no edit path can leave a stale map behind.
  const lodestone::GpInput in = lodestone::gp_input_for_site(*sd, c);
  const std::uint64_t hash = lodestone::gp_input_hash(in);
  Entry& e = entries_[{site, static_cast<int>(c)}];
  if (e.map && e.hash == hash) {
    // Fitted before the project had a file (the demo, a new project): keep the fit once it has one.
    if (!e.persisted) e.persisted = project_->storeGpHyper(site, c, hash, e.map->hyper);
    return e.map;
  }
  if (!e.map && !e.error.isEmpty() && e.hash == hash) {
    if (error) *error = e.error;
    return nullptr;
  }
  e = Entry{hash, nullptr, {}};
  try {
    auto m = std::make_shared<SiteMap>();
    int withValue = 0;
    for (const auto& fp : sd->fingerprints) withValue += std::isfinite(lodestone::value(fp.mean, c)) ? 1 : 0;
    m->fromWalks = withValue < 3;  // gp_input_for_site falls back to the walks below three fingerprints
    if (auto cached = project_->cachedGpHyper(site, c, hash)) {
      m->hyper = *cached;
      m->fromCache = true;
      e.persisted = true;
    } else {
      m->hyper = lodestone::fit_gp(in).hyper;
      ++fits_;
      e.persisted = project_->storeGpHyper(site, c, hash, m->hyper);
    }
    m->map = lodestone::GpFieldMap(in, m->hyper);
    e.map = std::move(m);
    return e.map;
  } catch (const std::exception& ex) {
    e.error = QString::fromStdString(ex.what());
    if (error) *error = e.error;
    return nullptr;
  }
}

}  // namespace lodestone::models
