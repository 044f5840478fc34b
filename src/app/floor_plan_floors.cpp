// FloorPlanTools, floors: the "Add floor..." dialog flow. The name is checked by ProjectModel
// (empty or taken names are refused with the reason, and the surveyor is asked again with what
// they typed), the floor is one undo step, and the new, still empty floor is offered its plan.
#include <QInputDialog>
#include <QMessageBox>

#include "floor_plan_tools.h"
#include "project_model.h"

namespace lodestone::app {

QGraphicsItem* FloorPlanTools::axesItem() const { return axes_; }

void FloorPlanTools::addFloor() {
  QString name;
  for (int n = project_->siteCount() + 1; name.isEmpty(); ++n) {
    const QString candidate = tr("Floor %1").arg(n);
    if (models::ProjectModel::checkSiteName(project_->project(), candidate).isEmpty()) name = candidate;
  }
  for (;;) {
    bool ok = false;
    name = QInputDialog::getText(this, tr("Add floor"), tr("Name of the new floor:"), QLineEdit::Normal, name, &ok);
    if (!ok) return;
    QString error;
    if (project_->addSite(name, &error)) break;
    QMessageBox::warning(this, tr("Cannot add the floor"), error);
  }
  setTool(Tool::Pan);
  const auto answer = QMessageBox::question(
      this, tr("Add floor"),
      tr("Floor \u201c%1\u201d was added and is now the current site. Import its floor plan image now?")
          .arg(name.trimmed()),
      QMessageBox::Yes | QMessageBox::No, QMessageBox::Yes);
  if (answer == QMessageBox::Yes) importPlan();
}

}  // namespace lodestone::app
