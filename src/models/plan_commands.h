// The floor plan's undoable edits, pushed onto ProjectModel::undoStack(): a site-geometry change
// (plan image, grid, rooms, obstacles), a re-framing (scale, origin or axis) that moves every
// positioned thing so it stays on its plan pixel, and adding a floor (site). Each commits through ProjectModel (project file
// first, then memory); a command whose first redo() fails marks itself obsolete, so a failed edit
// never enters the undo history.
#pragma once

#include <QString>
#include <QUndoCommand>

#include "survey/project.h"

namespace lodestone::models {

class ProjectModel;

// Replaces the site's geometry (everything in lodestone::Site) by `after`; undo restores `before`.
class SiteEditCommand : public QUndoCommand {
 public:
  SiteEditCommand(ProjectModel* project, int site, lodestone::Site before, lodestone::Site after, const QString& text);
  void redo() override;
  void undo() override;

 private:
  ProjectModel* project_;
  int site_;
  lodestone::Site before_, after_;
  bool first_ = true;
};

// Moves the site to a new plan frame (metres per pixel, origin pixel, axis rotation): rooms,
// obstacles, grid origin, fingerprints and walk waypoints keep their plan pixels (core
// reframe_site), one transaction each way (ProjectModel::reframeSite). Undo re-frames back.
class ReframeSiteCommand : public QUndoCommand {
 public:
  ReframeSiteCommand(ProjectModel* project, int site, lodestone::FloorPlan before, lodestone::FloorPlan after,
                     const QString& text);
  void redo() override;
  void undo() override;

 private:
  bool apply(const lodestone::FloorPlan& frame);
  ProjectModel* project_;
  int site_;
  lodestone::FloorPlan before_, after_;
  bool first_ = true;
};

// Adds `site` as the project's last site and selects it; undo deletes it from the file and the
// project again (the commands after it on the stack, its own edits, are undone first), redo adds
// the same site back.
class AddSiteCommand : public QUndoCommand {
 public:
  AddSiteCommand(ProjectModel* project, lodestone::Site site, const QString& text);
  void redo() override;
  void undo() override;

 private:
  ProjectModel* project_;
  lodestone::Site site_;
  int index_ = -1;     // where redo() put it
  int previous_ = -1;  // the current site before, selected again by undo()
  bool first_ = true;
};

}  // namespace lodestone::models
