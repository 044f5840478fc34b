// ProjectModel: project ownership, site selection, the open project file with per-edit commits and
// the user-facing messages for what can go wrong with a file.
#include "project_model.h"

#include <algorithm>
#include <exception>
#include <filesystem>

#include <QDateTime>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QRegularExpression>
#include <QStandardPaths>
#include <QUndoStack>

#include "core_text.h"
#include "gp_map_store.h"
#include "io/io_error.h"
#include "io/project_file.h"
#include "sim/demo_site.h"

namespace lodestone::models {

namespace {
void set_error(QString* error, const QString& message) {
  if (error) *error = message;
}
std::filesystem::path to_path(const QString& path) { return std::filesystem::path(path.toStdString()); }
bool same_file(const QString& a, const QString& b) {
  if (a.isEmpty() || b.isEmpty()) return false;
  const QFileInfo fa(a), fb(b);
  return fa.absoluteFilePath() == fb.absoluteFilePath() ||
         (fa.exists() && fb.exists() && fa.canonicalFilePath() == fb.canonicalFilePath());
}
bool valid_site(const lodestone::Project& p, int site) { return site >= 0 && site < static_cast<int>(p.sites.size()); }
}  // namespace

ProjectModel::ProjectModel(QObject* parent)
    : QObject(parent),
      autosaveFolder_(QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) + QStringLiteral("/autosave")),
      undo_(new QUndoStack(this)),
      gpMaps_(new GpMapStore(this, this)) {}

ProjectModel::~ProjectModel() {
  undo_->clear();  // commands refer to this model; drop them before the file closes
}

void ProjectModel::setProject(lodestone::Project project, const QString& filePath) {
  emit aboutToChangeSite();
  undo_->clear();
  file_.reset();
  autosave_ = false;
  project_ = std::move(project);
  filePath_ = filePath;
  current_ = project_.sites.empty() ? -1 : 0;
  emit projectChanged();
  emit siteChanged();
  emit fileChanged(filePath_);
}

std::optional<lodestone::GpHyper> ProjectModel::cachedGpHyper(int site, lodestone::Component c,
                                                              std::uint64_t inputHash) const {
  if (!file_ || !valid_site(project_, site)) return std::nullopt;
  try {
    return file_->cached_gp_hyper(project_.sites[static_cast<size_t>(site)].site.name, c, inputHash);
  } catch (const std::exception&) {
    return std::nullopt;  // an unreadable cache is a miss
  }
}

bool ProjectModel::storeGpHyper(int site, lodestone::Component c, std::uint64_t inputHash, const lodestone::GpHyper& h) {
  if (!file_ || !valid_site(project_, site)) return false;
  try {
    file_->store_gp_hyper(project_.sites[static_cast<size_t>(site)].site.name, c, inputHash, h);
    return true;
  } catch (const std::exception&) {
    return false;  // dropped on purpose (see the header): the next open fits again
  }
}

void ProjectModel::loadDemo() { setProject(lodestone::make_demo_project()); }

bool ProjectModel::loadFile(const QString& path, QString* error) {
  if (same_file(path, filePath_) && file_) return true;  // already open here; it holds every edit
  try {
    auto file = std::make_unique<lodestone::ProjectFile>(lodestone::ProjectFile::open(to_path(path)));
    lodestone::Project loaded = file->load();
    setProject(std::move(loaded), path);
    file_ = std::move(file);
    emit fileChanged(filePath_);
    return true;
  } catch (const lodestone::IoError& e) {
    set_error(error, describeIoError(e));
  } catch (const std::exception& e) {
    set_error(error, tr("%1: could not be read (%2).").arg(path, QString::fromStdString(e.what())));
  }
  return false;
}

bool ProjectModel::saveFile(const QString& path, QString* error) {
  if (same_file(path, filePath_) && file_) {
    autosave_ = false;
    return true;
  }
  try {
    // Close ours first if it is the target (it was never opened yet, or it is the autosave).
    lodestone::save_project(project_, to_path(path));
    auto file = std::make_unique<lodestone::ProjectFile>(lodestone::ProjectFile::open(to_path(path)));
    const QString oldAutosave = autosave_ ? filePath_ : QString();
    file_ = std::move(file);  // ids are kept by save_project, so the undo stack stays valid
    filePath_ = path;
    autosave_ = false;
    if (!oldAutosave.isEmpty()) QFile::remove(oldAutosave);  // its content now lives in `path`
    emit projectChanged();
    emit fileChanged(filePath_);
    return true;
  } catch (const lodestone::IoError& e) {
    set_error(error, describeIoError(e));
  } catch (const std::exception& e) {
    set_error(error, tr("%1: could not be written (%2).").arg(path, QString::fromStdString(e.what())));
  }
  return false;
}

bool ProjectModel::ensureFile() {
  if (file_) return true;
  QString path = filePath_;
  bool autosave = false;
  if (path.isEmpty()) {
    if (!QDir().mkpath(autosaveFolder_)) {
      emit editFailed(tr("Cannot create the autosave folder %1: nothing was recorded.").arg(autosaveFolder_));
      return false;
    }
    QString base = project_.name.empty() ? tr("Untitled") : QString::fromStdString(project_.name);
    base.replace(QRegularExpression(QStringLiteral("[^A-Za-z0-9_-]+")), QStringLiteral("-"));
    const QString stamp = QDateTime::currentDateTime().toString(QStringLiteral("yyyyMMdd-HHmmss"));
    path = QDir(autosaveFolder_).filePath(QStringLiteral("%1-%2.lodestone").arg(base, stamp));
    for (int n = 2; QFileInfo::exists(path); ++n)
      path = QDir(autosaveFolder_).filePath(QStringLiteral("%1-%2-%3.lodestone").arg(base, stamp).arg(n));
    autosave = true;
  }
  try {
    lodestone::save_project(project_, to_path(path));
    file_ = std::make_unique<lodestone::ProjectFile>(lodestone::ProjectFile::open(to_path(path)));
    // Ids assigned by the file: reload them so later edits address the right rows.
    const lodestone::Project stored = file_->load();
    for (size_t s = 0; s < project_.sites.size() && s < stored.sites.size(); ++s) {
      auto& fps = project_.sites[s].fingerprints;
      const auto& sfps = stored.sites[s].fingerprints;
      for (size_t k = 0; k < fps.size() && k < sfps.size(); ++k) fps[k].id = sfps[k].id;
      auto& walks = project_.sites[s].walks;
      const auto& swalks = stored.sites[s].walks;
      for (size_t k = 0; k < walks.size() && k < swalks.size(); ++k) walks[k].id = swalks[k].id;
    }
  } catch (const std::exception& e) {
    file_.reset();
    emit editFailed(tr("Cannot write the project file (%1): nothing was recorded.").arg(QString::fromStdString(e.what())));
    return false;
  }
  filePath_ = path;
  autosave_ = autosave;
  emit projectChanged();
  emit fileChanged(filePath_);
  return true;
}

template <typename Edit>
bool ProjectModel::commit(int site, Edit&& edit) {
  if (!valid_site(project_, site) || !ensureFile()) return false;
  try {
    edit(*file_, project_.sites[static_cast<size_t>(site)].site.name);
    return true;
  } catch (const std::exception& e) {
    emit editFailed(tr("The change was not recorded: %1").arg(QString::fromStdString(e.what())));
    return false;
  }
}

void ProjectModel::beginEdit(int site) {
  if (site == current_) emit aboutToChangeSite();
}

void ProjectModel::endEdit(int site, bool walks) {
  if (walks) emit walksChanged(site); else emit fingerprintsChanged(site);
  if (site == current_) emit siteChanged();
}

std::int64_t ProjectModel::addFingerprint(int site, lodestone::Fingerprint fp, int row) {
  if (!commit(site, [&](lodestone::ProjectFile& f, const std::string& name) { f.add_fingerprint(name, fp); }))
    return 0;
  auto& fps = project_.sites[static_cast<size_t>(site)].fingerprints;
  beginEdit(site);
  const std::int64_t id = fp.id;
  const size_t at = (row < 0 || row > static_cast<int>(fps.size())) ? fps.size() : static_cast<size_t>(row);
  fps.insert(fps.begin() + static_cast<long>(at), std::move(fp));
  endEdit(site, false);
  return id;
}

int ProjectModel::fingerprintRow(int site, std::int64_t id) const {
  if (!valid_site(project_, site) || id <= 0) return -1;
  const auto& fps = project_.sites[static_cast<size_t>(site)].fingerprints;
  for (size_t k = 0; k < fps.size(); ++k)
    if (fps[k].id == id) return static_cast<int>(k);
  return -1;
}

bool ProjectModel::removeFingerprint(int site, std::int64_t id, lodestone::Fingerprint* removed, int* row) {
  const int r = fingerprintRow(site, id);
  if (r < 0) {
    emit editFailed(tr("The fingerprint to delete is no longer in the project."));
    return false;
  }
  if (!commit(site, [&](lodestone::ProjectFile& f, const std::string&) { f.delete_fingerprint(id); })) return false;
  auto& fps = project_.sites[static_cast<size_t>(site)].fingerprints;
  beginEdit(site);
  if (removed) *removed = std::move(fps[static_cast<size_t>(r)]);
  if (row) *row = r;
  fps.erase(fps.begin() + r);
  endEdit(site, false);
  return true;
}

bool ProjectModel::replaceFingerprint(int site, const lodestone::Fingerprint& fp) {
  const int r = fingerprintRow(site, fp.id);
  if (r < 0) {
    emit editFailed(tr("The fingerprint to change is no longer in the project."));
    return false;
  }
  if (!commit(site, [&](lodestone::ProjectFile& f, const std::string&) { f.update_fingerprint(fp); })) return false;
  beginEdit(site);
  project_.sites[static_cast<size_t>(site)].fingerprints[static_cast<size_t>(r)] = fp;
  endEdit(site, false);
  return true;
}

std::vector<std::int64_t> ProjectModel::addFingerprints(int site, std::vector<lodestone::Fingerprint> fps) {
  std::vector<std::int64_t> ids;
  const bool ok = commit(site, [&](lodestone::ProjectFile& f, const std::string& name) {
    try {
      for (lodestone::Fingerprint& fp : fps) ids.push_back(f.add_fingerprint(name, fp));
    } catch (...) {
      for (std::int64_t id : ids) {
        try {
          f.delete_fingerprint(id);
        } catch (...) {
        }
      }
      throw;
    }
  });
  if (!ok) return {};
  beginEdit(site);
  auto& dest = project_.sites[static_cast<size_t>(site)].fingerprints;
  for (lodestone::Fingerprint& fp : fps) dest.push_back(std::move(fp));
  endEdit(site, false);
  return ids;
}

bool ProjectModel::removeFingerprints(int site, const std::vector<std::int64_t>& ids) {
  if (!commit(site, [&](lodestone::ProjectFile& f, const std::string&) {
        for (std::int64_t id : ids) f.delete_fingerprint(id);
      }))
    return false;
  beginEdit(site);
  auto& fps = project_.sites[static_cast<size_t>(site)].fingerprints;
  std::erase_if(fps, [&](const lodestone::Fingerprint& fp) { return std::find(ids.begin(), ids.end(), fp.id) != ids.end(); });
  endEdit(site, false);
  return true;
}

std::int64_t ProjectModel::addWalk(int site, lodestone::Walk walk) {
  if (!commit(site, [&](lodestone::ProjectFile& f, const std::string& name) { f.add_walk(name, walk); })) return 0;
  beginEdit(site);
  auto& walks = project_.sites[static_cast<size_t>(site)].walks;
  walks.push_back(std::move(walk));
  const std::int64_t id = walks.back().id;
  endEdit(site, true);
  return id;
}

bool ProjectModel::removeWalk(int site, std::int64_t id) {
  if (!valid_site(project_, site)) return false;
  auto& walks = project_.sites[static_cast<size_t>(site)].walks;
  auto it = std::find_if(walks.begin(), walks.end(), [id](const lodestone::Walk& w) { return w.id == id; });
  if (it == walks.end() || id <= 0) {
    emit editFailed(tr("The walk to delete is no longer in the project."));
    return false;
  }
  if (!commit(site, [&](lodestone::ProjectFile& f, const std::string&) { f.delete_walk(id); })) return false;
  beginEdit(site);
  walks.erase(it);
  endEdit(site, true);
  return true;
}

bool ProjectModel::updateSite(int site, const lodestone::Site& data) {
  if (!valid_site(project_, site) || data.name != project_.sites[static_cast<size_t>(site)].site.name) return false;
  if (!commit(site, [&](lodestone::ProjectFile& f, const std::string&) { f.update_site(data); })) return false;
  beginEdit(site);
  project_.sites[static_cast<size_t>(site)].site = data;
  if (site == current_) emit siteChanged();
  return true;
}

std::int64_t ProjectModel::addCalibration(lodestone::CalibrationRecord record) {
  if (!ensureFile()) return 0;
  try {
    record.id = 0;
    file_->save_calibration(record);
  } catch (const std::exception& e) {
    emit editFailed(tr("The calibration was not recorded: %1").arg(QString::fromStdString(e.what())));
    return 0;
  }
  project_.calibrations.push_back(record);
  return record.id;
}

QString ProjectModel::projectName() const { return QString::fromStdString(project_.name); }

QStringList ProjectModel::siteNames() const {
  QStringList names;
  for (const auto& s : project_.sites) names << QString::fromStdString(s.site.name);
  return names;
}

void ProjectModel::setCurrentSiteIndex(int index) {
  if (index < 0 || index >= siteCount() || index == current_) return;
  emit aboutToChangeSite();
  current_ = index;
  emit siteChanged();
}

const lodestone::SiteData* ProjectModel::site(int index) const {
  if (!valid_site(project_, index)) return nullptr;
  return &project_.sites[static_cast<size_t>(index)];
}

const lodestone::SiteData* ProjectModel::currentSite() const { return site(current_); }

QString ProjectModel::currentSiteName() const {
  const auto* s = currentSite();
  return s ? QString::fromStdString(s->site.name) : QString();
}

int ProjectModel::fingerprintCount() const {
  const auto* s = currentSite();
  return s ? static_cast<int>(s->fingerprints.size()) : 0;
}

}  // namespace lodestone::models
