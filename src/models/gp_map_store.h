// GpMapStore: the Gaussian-process maps of the open project's sites, one per site and field
// component, shared by every model that shows or uses a map (heatmaps, survey guidance, change
// detection, the live band warning). A map is built on first use and rebuilt only when its inputs
// change (their hash, gpmap/gp_site_map.h); the slow part, the hyper-parameter fit, is kept in the
// project file (ProjectModel::cachedGpHyper) so reopening a project does not refit.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <utility>

#include <QObject>
#include <QString>

#include "field/field_components.h"
#include "gpmap/gp_fit.h"
#include "gpmap/gp_map.h"

namespace lodestone::models {

class ProjectModel;

struct SiteMap {
  lodestone::GpFieldMap map;
  lodestone::GpHyper hyper;
  bool fromCache = false;   // the fit came from the project file
  bool fromWalks = false;   // built from walk readings (the site has too few fingerprints)
};

class GpMapStore : public QObject {
  Q_OBJECT

 public:
  explicit GpMapStore(ProjectModel* project, QObject* parent = nullptr);

  // The map of site `site`'s component c, or null with *error (if given) saying why there is none
  // (too few readings, all at one point, no site). Shared: a holder keeps its map after the store
  // has moved on to a newer one.
  std::shared_ptr<const SiteMap> map(int site, lodestone::Component c, QString* error = nullptr);

  // Fits made since the store was created (a test sees whether the cache was used).
  int fitCount() const { return fits_; }

 private:
  struct Entry {
    std::uint64_t hash = 0;
    std::shared_ptr<const SiteMap> map;   // null when the inputs make no map
    QString error;
    bool persisted = false;   // the fit is in the project file
  };
  ProjectModel* project_;
  std::map<std::pair<int, int>, Entry> entries_;   // (site index, component)
  int fits_ = 0;
};

}  // namespace lodestone::models
