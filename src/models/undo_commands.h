// The survey's undoable edits (QUndoStack in ProjectModel::undoStack()). Each command changes the
// project through ProjectModel, which commits it to the project file first and then notifies the
// models; a command whose first redo() fails marks itself obsolete, so the stack drops it and the
// failed edit never appears in the undo history.
#pragma once

#include <cstdint>
#include <vector>

#include <QString>
#include <QUndoCommand>

#include "survey/project.h"

namespace lodestone::models {

class ProjectModel;

// A new capture: appends `fp` to the site, or, when `replaces` is the id of the cell's earlier
// fingerprint (a re-capture), replaces that one in place (undo brings the old capture back).
class CaptureCellCommand : public QUndoCommand {
 public:
  CaptureCellCommand(ProjectModel* project, int site, lodestone::Fingerprint fp, std::int64_t replaces = 0);
  void redo() override;
  void undo() override;
  std::int64_t fingerprintId() const { return id_; }

 private:
  ProjectModel* project_;
  int site_;
  lodestone::Fingerprint new_;
  lodestone::Fingerprint old_;  // only for a re-capture
  bool replace_;
  std::int64_t id_ = 0;
};

class DeleteFingerprintCommand : public QUndoCommand {
 public:
  DeleteFingerprintCommand(ProjectModel* project, int site, std::int64_t id);
  void redo() override;
  void undo() override;

 private:
  ProjectModel* project_;
  int site_;
  std::int64_t id_;
  lodestone::Fingerprint removed_;
  int row_ = -1;
};

// Sets the note of one fingerprint; typing into the note field merges into one undo step per cell.
class EditNoteCommand : public QUndoCommand {
 public:
  EditNoteCommand(ProjectModel* project, int site, std::int64_t id, QString note);
  void redo() override;
  void undo() override;
  int id() const override { return 0x4e4f5445; }  // "NOTE"
  bool mergeWith(const QUndoCommand* other) override;

 private:
  bool apply(const std::string& note);
  ProjectModel* project_;
  int site_;
  std::int64_t fp_id_;
  std::string old_, new_;
  bool first_ = true;
};

class AddWalkCommand : public QUndoCommand {
 public:
  AddWalkCommand(ProjectModel* project, int site, lodestone::Walk walk);
  void redo() override;
  void undo() override;

 private:
  ProjectModel* project_;
  int site_;
  lodestone::Walk walk_;
};

// Several fingerprints at once (a walk binned into cells): one undo step.
class AddFingerprintsCommand : public QUndoCommand {
 public:
  AddFingerprintsCommand(ProjectModel* project, int site, std::vector<lodestone::Fingerprint> fps, const QString& text);
  void redo() override;
  void undo() override;

 private:
  ProjectModel* project_;
  int site_;
  std::vector<lodestone::Fingerprint> fps_;
  std::vector<std::int64_t> ids_;
};

}  // namespace lodestone::models
