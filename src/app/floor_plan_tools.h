// FloorPlanTools: the plan-editing bar of the Floor plan page and the click handling behind it:
// add a floor, import a plan image, set the scale (two clicks and a typed distance, with the
// short-reference warnings), set the origin and the direction of the x axis (shown as an arrow
// pair at the origin), draw rooms (named polygons) and obstacles (two corners), choose the grid,
// undo and redo. Edits go through models::PlanEditor onto the project's undo stack; this
// widget only collects clicks and draws the shape being drawn.
#pragma once

#include <QList>
#include <QPointF>
#include <QWidget>

class QAbstractButton;
class QButtonGroup;
class QComboBox;
class QDoubleSpinBox;
class QGraphicsItem;
class QGraphicsPathItem;
class QLabel;
class QLineEdit;
class QPushButton;
class QSlider;
class QStackedWidget;

namespace lodestone::models {
class FloorPlanModel;
class PlanEditor;
class ProjectModel;
}  // namespace lodestone::models

namespace lodestone::app {

class FloorPlanView;

class FloorPlanTools : public QWidget {
  Q_OBJECT

 public:
  enum class Tool { Pan, Scale, Origin, Axis, Room, Obstacle };
  Q_ENUM(Tool)

  FloorPlanTools(models::ProjectModel* project, models::FloorPlanModel* plan, FloorPlanView* view,
                 QWidget* parent = nullptr);

  models::PlanEditor* editor() const { return editor_; }
  Tool tool() const { return tool_; }
  void setTool(Tool tool);
  QString instructions() const;                 // the line telling the surveyor what to do next
  int pendingPoints() const { return static_cast<int>(points_.size()); }
  bool importPlanFile(const QString& path);     // false (message shown) on a bad file
  QGraphicsItem* axesItem() const;              // the x/y arrows at the site origin

 public slots:
  void importPlan();    // asks for a file
  // "Add floor...": asks for a name (again, with the reason, after an empty or taken one), adds
  // the floor as one undo step, selects it and offers to import its plan (floor_plan_floors.cpp).
  void addFloor();
  void applyScale();    // uses the two clicked points and the typed distance
  void finishShape();   // closes the room being drawn
  void cancelShape();
  void editGeoReference();  // the Geo-reference dialog, applied as one undo step

 signals:
  void failed(const QString& message);  // the page shows it in a dialog

 private:
  QWidget* buildToolRow();
  QWidget* buildContextRow();
  void handleClick(const QPointF& site);
  void updatePreview();
  void updateFromModel();
  void updateScaleCheck();
  void report(bool ok, const QString& error);

  models::ProjectModel* project_;
  models::FloorPlanModel* plan_;
  FloorPlanView* view_;
  models::PlanEditor* editor_;
  Tool tool_ = Tool::Pan;
  QList<QPointF> points_;  // site metres of the clicks of the tool in use
  QGraphicsPathItem* preview_ = nullptr;
  QGraphicsItem* axes_ = nullptr;

  QButtonGroup* tools_;
  QComboBox* cell_;
  QDoubleSpinBox* offsetX_;
  QDoubleSpinBox* offsetY_;
  QSlider* planOpacity_;
  QLabel* scaleLabel_;
  QLabel* help_;
  QStackedWidget* context_;
  QDoubleSpinBox* distance_;
  QPushButton* applyScale_;
  QLabel* scaleCheck_;
  QLineEdit* roomName_;
  QPushButton* finish_;
};

}  // namespace lodestone::app
