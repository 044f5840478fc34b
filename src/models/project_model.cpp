// ProjectModel: project ownership, site selection and file I/O with user-facing error messages.
#include "project_model.h"

#include <exception>
#include <filesystem>

#include "sim/demo_site.h"

#if __has_include("io/project_file.h")
#include "io/io_error.h"
#include "io/project_file.h"
#define LODESTONE_HAVE_PROJECT_FILE 1
#else
#define LODESTONE_HAVE_PROJECT_FILE 0
#endif

namespace lodestone::models {

namespace {
void set_error(QString* error, const QString& message) {
  if (error) *error = message;
}
#if LODESTONE_HAVE_PROJECT_FILE
std::filesystem::path to_path(const QString& path) { return std::filesystem::path(path.toStdString()); }
#endif
}  // namespace

ProjectModel::ProjectModel(QObject* parent) : QObject(parent) {}
ProjectModel::~ProjectModel() = default;

void ProjectModel::setProject(lodestone::Project project, const QString& filePath) {
  emit aboutToChangeSite();
  project_ = std::move(project);
  filePath_ = filePath;
  current_ = project_.sites.empty() ? -1 : 0;
  emit projectChanged();
  emit siteChanged();
}

void ProjectModel::loadDemo() { setProject(lodestone::make_demo_project()); }

bool ProjectModel::canReadWriteFiles() { return LODESTONE_HAVE_PROJECT_FILE != 0; }

bool ProjectModel::loadFile(const QString& path, QString* error) {
#if LODESTONE_HAVE_PROJECT_FILE
  try {
    setProject(lodestone::load_project(to_path(path)), path);
    return true;
  } catch (const lodestone::IoError& e) {
    set_error(error, QString::fromStdString(e.what()));
  } catch (const std::exception& e) {
    set_error(error, tr("%1: could not be read (%2).").arg(path, QString::fromStdString(e.what())));
  }
  return false;
#else
  set_error(error, tr("%1: this build of Lodestone cannot read project files.").arg(path));
  return false;
#endif
}

bool ProjectModel::saveFile(const QString& path, QString* error) {
#if LODESTONE_HAVE_PROJECT_FILE
  try {
    lodestone::save_project(project_, to_path(path));
    filePath_ = path;
    emit projectChanged();
    return true;
  } catch (const lodestone::IoError& e) {
    set_error(error, QString::fromStdString(e.what()));
  } catch (const std::exception& e) {
    set_error(error, tr("%1: could not be written (%2).").arg(path, QString::fromStdString(e.what())));
  }
  return false;
#else
  set_error(error, tr("%1: this build of Lodestone cannot write project files.").arg(path));
  return false;
#endif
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

const lodestone::SiteData* ProjectModel::currentSite() const {
  if (current_ < 0 || current_ >= siteCount()) return nullptr;
  return &project_.sites[static_cast<size_t>(current_)];
}

QString ProjectModel::currentSiteName() const {
  const auto* s = currentSite();
  return s ? QString::fromStdString(s->site.name) : QString();
}

int ProjectModel::fingerprintCount() const {
  const auto* s = currentSite();
  return s ? static_cast<int>(s->fingerprints.size()) : 0;
}

}  // namespace lodestone::models
