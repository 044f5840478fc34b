// Undo commands of the survey: thin wrappers that call ProjectModel's committed edits.
#include "undo_commands.h"

#include <QCoreApplication>
#include <QLocale>

#include "project_model.h"

namespace lodestone::models {

namespace {
QString cellText(const lodestone::Fingerprint& fp) {
  return QCoreApplication::translate("Survey", "(%1, %2) m")
      .arg(QLocale().toString(fp.position.x, 'f', 2))
      .arg(QLocale().toString(fp.position.y, 'f', 2));
}
}  // namespace

CaptureCellCommand::CaptureCellCommand(ProjectModel* project, int site, lodestone::Fingerprint fp, std::int64_t replaces)
    : project_(project), site_(site), new_(std::move(fp)), replace_(replaces > 0) {
  if (replace_) {
    const int row = project_->fingerprintRow(site_, replaces);
    replace_ = row >= 0;
    if (replace_) {
      old_ = project_->site(site_)->fingerprints[static_cast<size_t>(row)];
      new_.id = old_.id;
      new_.note = old_.note;  // the surveyor's note belongs to the cell, not to one capture
    }
  }
  setText(replace_ ? QCoreApplication::translate("Survey", "Re-capture %1").arg(cellText(new_))
                   : QCoreApplication::translate("Survey", "Capture %1").arg(cellText(new_)));
}

void CaptureCellCommand::redo() {
  if (replace_) {
    if (!project_->replaceFingerprint(site_, new_)) setObsolete(true);
    id_ = new_.id;
    return;
  }
  new_.id = 0;
  id_ = project_->addFingerprint(site_, new_);
  if (id_ == 0) setObsolete(true);
}

void CaptureCellCommand::undo() {
  const bool ok = replace_ ? project_->replaceFingerprint(site_, old_) : project_->removeFingerprint(site_, id_);
  if (!ok) setObsolete(true);
}

DeleteFingerprintCommand::DeleteFingerprintCommand(ProjectModel* project, int site, std::int64_t id)
    : project_(project), site_(site), id_(id) {
  const int row = project_->fingerprintRow(site, id);
  setText(row >= 0 ? QCoreApplication::translate("Survey", "Delete %1")
                         .arg(cellText(project_->site(site)->fingerprints[static_cast<size_t>(row)]))
                   : QCoreApplication::translate("Survey", "Delete fingerprint"));
}

void DeleteFingerprintCommand::redo() {
  if (!project_->removeFingerprint(site_, id_, &removed_, &row_)) setObsolete(true);
}

void DeleteFingerprintCommand::undo() {
  removed_.id = 0;
  id_ = project_->addFingerprint(site_, removed_, row_);  // the file gives it a new id
  if (id_ == 0) setObsolete(true);
}

EditNoteCommand::EditNoteCommand(ProjectModel* project, int site, std::int64_t id, QString note)
    : project_(project), site_(site), fp_id_(id), new_(note.toStdString()) {
  const int row = project_->fingerprintRow(site, id);
  if (row >= 0) old_ = project_->site(site)->fingerprints[static_cast<size_t>(row)].note;
  setText(QCoreApplication::translate("Survey", "Edit note"));
}

bool EditNoteCommand::apply(const std::string& note) {
  const int row = project_->fingerprintRow(site_, fp_id_);
  if (row < 0) return false;
  lodestone::Fingerprint fp = project_->site(site_)->fingerprints[static_cast<size_t>(row)];
  fp.note = note;
  return project_->replaceFingerprint(site_, fp);
}

void EditNoteCommand::redo() {
  if (!apply(new_) && first_) setObsolete(true);
  first_ = false;
}

void EditNoteCommand::undo() {
  if (!apply(old_)) setObsolete(true);
}

bool EditNoteCommand::mergeWith(const QUndoCommand* other) {
  const auto* o = static_cast<const EditNoteCommand*>(other);
  if (o->fp_id_ != fp_id_ || o->site_ != site_) return false;
  new_ = o->new_;
  return true;
}

AddWalkCommand::AddWalkCommand(ProjectModel* project, int site, lodestone::Walk walk)
    : project_(project), site_(site), walk_(std::move(walk)) {
  setText(QCoreApplication::translate("Survey", "Record walk %1").arg(QString::fromStdString(walk_.name)));
}

void AddWalkCommand::redo() {
  walk_.id = 0;
  walk_.id = project_->addWalk(site_, walk_);
  if (walk_.id == 0) setObsolete(true);
}

void AddWalkCommand::undo() {
  if (!project_->removeWalk(site_, walk_.id)) setObsolete(true);
}

AddFingerprintsCommand::AddFingerprintsCommand(ProjectModel* project, int site, std::vector<lodestone::Fingerprint> fps,
                                               const QString& text)
    : project_(project), site_(site), fps_(std::move(fps)) {
  setText(text);
}

void AddFingerprintsCommand::redo() {
  for (lodestone::Fingerprint& fp : fps_) fp.id = 0;
  ids_ = project_->addFingerprints(site_, fps_);
  if (ids_.empty() && !fps_.empty()) setObsolete(true);
}

void AddFingerprintsCommand::undo() {
  if (!project_->removeFingerprints(site_, ids_)) setObsolete(true);
  ids_.clear();
}

}  // namespace lodestone::models
