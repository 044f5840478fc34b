// Plan edits as QUndoCommands over ProjectModel's committed edits.
#include "plan_commands.h"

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

// One call, one transaction, one notification: models rebuilding once per moved fingerprint
// would take seconds on a house, and a half-written frame would scatter the survey over the plan.
bool ReframeSiteCommand::apply(const lodestone::FloorPlan& frame) { return project_->reframeSite(site_, frame); }

void ReframeSiteCommand::redo() {
  const bool ok = apply(after_);
  if (first_ && !ok) setObsolete(true);
  first_ = false;
}

void ReframeSiteCommand::undo() { apply(before_); }

AddSiteCommand::AddSiteCommand(ProjectModel* project, lodestone::Site site, const QString& text)
    : QUndoCommand(text), project_(project), site_(std::move(site)) {}

void AddSiteCommand::redo() {
  previous_ = project_->currentSiteIndex();
  const bool ok = project_->appendSite(site_);
  index_ = ok ? project_->siteCount() - 1 : -1;
  if (first_ && !ok) setObsolete(true);
  first_ = false;
}

void AddSiteCommand::undo() {
  // Only ever the last site: every later command on the stack (its own edits) is undone already.
  if (index_ < 0 || index_ != project_->siteCount() - 1 || project_->site(index_)->site.name != site_.name) return;
  if (project_->removeSite(index_)) project_->setCurrentSiteIndex(previous_);
}

}  // namespace lodestone::models
