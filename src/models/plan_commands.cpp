// Plan edits as QUndoCommands over ProjectModel's committed edits.
#include "plan_commands.h"

#include <QCoreApplication>
#include <QSignalBlocker>

#include "project_model.h"
#include "survey/plan_scale.h"

namespace lodestone::models {

SiteEditCommand::SiteEditCommand(ProjectModel* project, int site, lodestone::Site before, lodestone::Site after,
                                 const QString& text)
    : QUndoCommand(text), project_(project), site_(site), before_(std::move(before)), after_(std::move(after)) {}

void SiteEditCommand::redo() {
  const bool ok = project_->updateSite(site_, after_);
  if (first_ && !ok) setObsolete(true);
  first_ = false;
}

void SiteEditCommand::undo() { project_->updateSite(site_, before_); }

ReframeSiteCommand::ReframeSiteCommand(ProjectModel* project, int site, lodestone::FloorPlan before,
                                       lodestone::FloorPlan after, const QString& text)
    : QUndoCommand(text), project_(project), site_(site), before_(std::move(before)), after_(std::move(after)) {}

bool ReframeSiteCommand::apply(const lodestone::FloorPlan& frame) {
  const lodestone::SiteData* current = project_->site(site_);
  if (!current) return false;
  lodestone::SiteData moved = *current;
  lodestone::reframe_site(moved, frame);
  // One notification for the whole re-framing: every fingerprint moves, and models rebuilding
  // once per fingerprint would take seconds on a house. The file gets one commit per row.
  const bool isCurrent = site_ == project_->currentSiteIndex();
  if (isCurrent) emit project_->aboutToChangeSite();
  bool ok = true;
  {
    const QSignalBlocker quiet(project_);
    ok = project_->updateSite(site_, moved.site);
    // The first commit of a new project assigns the fingerprint ids; take them over.
    for (size_t k = 0; ok && k < moved.fingerprints.size(); ++k) moved.fingerprints[k].id = current->fingerprints[k].id;
    for (size_t k = 0; ok && k < moved.fingerprints.size(); ++k)
      if (moved.fingerprints[k].position != current->fingerprints[k].position)
        ok = project_->replaceFingerprint(site_, moved.fingerprints[k]);
  }
  emit project_->fingerprintsChanged(site_);
  if (isCurrent) emit project_->siteChanged();
  if (!ok) emit project_->editFailed(QCoreApplication::translate("ReframeSiteCommand", "The new plan frame could not be recorded completely."));
  return ok;
}

void ReframeSiteCommand::redo() {
  const bool ok = apply(after_);
  if (first_ && !ok) setObsolete(true);
  first_ = false;
}

void ReframeSiteCommand::undo() { apply(before_); }

}  // namespace lodestone::models
