// ProjectModel's site-level edits: re-framing a site (one project-file transaction for every
// position it holds) and adding or removing a site (floor), with the undoable "Add floor" on top.
// Like every other edit, each one commits to the project file first and changes memory only when
// that worked.
#include <exception>

#include <QUndoStack>

#include "io/project_file.h"
#include "plan_commands.h"
#include "project_model.h"
#include "survey/plan_scale.h"

namespace lodestone::models {

bool ProjectModel::reframeSite(int site, const lodestone::FloorPlan& frame) {
  if (site < 0 || site >= siteCount() || !ensureFile()) return false;
  // Copied after ensureFile(): the first commit of a new project assigns the ids this write needs.
  lodestone::SiteData moved = project_.sites[static_cast<size_t>(site)];
  lodestone::reframe_site(moved, frame);
  try {
    file_->replace_site_frame(moved);
  } catch (const std::exception& e) {
    emit editFailed(tr("The new plan frame was not recorded (the old one is kept): %1")
                        .arg(QString::fromStdString(e.what())));
    return false;
  }
  beginEdit(site);
  project_.sites[static_cast<size_t>(site)] = std::move(moved);
  emit walksChanged(site);
  endEdit(site, false);
  return true;
}

QString ProjectModel::checkSiteName(const lodestone::Project& project, const QString& name) {
  const QString trimmed = name.trimmed();
  if (trimmed.isEmpty()) return tr("A floor needs a name.");
  if (project.find_site(trimmed.toStdString()))
    return tr("There is already a floor called \u201c%1\u201d; choose another name.").arg(trimmed);
  return {};
}

bool ProjectModel::appendSite(const lodestone::Site& site) {
  if (!checkSiteName(project_, QString::fromStdString(site.name)).isEmpty() || !ensureFile()) return false;
  try {
    file_->add_site(site);
  } catch (const std::exception& e) {
    emit editFailed(tr("The floor was not added: %1").arg(QString::fromStdString(e.what())));
    return false;
  }
  emit aboutToChangeSite();
  lodestone::SiteData data;
  data.site = site;
  project_.sites.push_back(std::move(data));
  current_ = siteCount() - 1;
  emit projectChanged();  // the site list
  emit siteChanged();
  return true;
}

bool ProjectModel::removeSite(int site) {
  if (site < 0 || site >= siteCount() || !ensureFile()) return false;
  try {
    file_->delete_site(project_.sites[static_cast<size_t>(site)].site.name);
  } catch (const std::exception& e) {
    emit editFailed(tr("The floor was not removed: %1").arg(QString::fromStdString(e.what())));
    return false;
  }
  emit aboutToChangeSite();
  project_.sites.erase(project_.sites.begin() + site);
  if (current_ >= siteCount()) current_ = siteCount() - 1;
  else if (current_ > site) --current_;
  emit projectChanged();
  emit siteChanged();
  return true;
}

bool ProjectModel::addSite(const QString& name, QString* error) {
  const QString why = checkSiteName(project_, name);
  if (!why.isEmpty()) {
    if (error) *error = why;
    return false;
  }
  lodestone::Site site;
  site.name = name.trimmed().toStdString();
  const int before = undo_->index();
  undo_->push(new AddSiteCommand(this, site, tr("Add floor %1").arg(name.trimmed())));
  if (undo_->index() > before) return true;
  if (error) *error = tr("The floor could not be recorded in the project file.");
  return false;
}

}  // namespace lodestone::models
