// FloorPlanTools: tool buttons, grid and opacity controls, and the click state machine of each
// tool (scale: two points; origin: one; room: a polygon; obstacle: two corners).
#include "floor_plan_tools.h"

#include <cmath>

#include <QButtonGroup>
#include <QComboBox>
#include <QCursor>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QGraphicsPathItem>
#include <QGraphicsScene>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QLineF>
#include <QLocale>
#include <QPushButton>
#include <QShortcut>
#include <QSignalBlocker>
#include <QSlider>
#include <QStackedWidget>
#include <QToolButton>
#include <QUndoStack>
#include <QVBoxLayout>

#include "floor_plan_model.h"
#include "floor_plan_view.h"
#include "geo_reference_dialog.h"
#include "plan_axes_item.h"
#include "plan_editor.h"
#include "project_model.h"

namespace lodestone::app {

using Tool = FloorPlanTools::Tool;

namespace {
enum ContextPage { NoContext, ScaleContext, RoomContext };
}  // namespace

FloorPlanTools::FloorPlanTools(models::ProjectModel* project, models::FloorPlanModel* plan, FloorPlanView* view,
                               QWidget* parent)
    : QWidget(parent), project_(project), plan_(plan), view_(view), editor_(new models::PlanEditor(project, this)) {
  setObjectName(QStringLiteral("floorPlanTools"));
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(2);
  layout->addWidget(buildToolRow());
  layout->addWidget(buildContextRow());

  QPen pen(QColor(220, 20, 60), 2.0, Qt::DashLine);
  pen.setCosmetic(true);
  preview_ = view_->scene()->addPath(QPainterPath(), pen);
  preview_->setZValue(FloorPlanView::OverlayLayer);
  axes_ = new PlanAxesItem;  // scene (0, 0) is the site origin, whatever the frame
  axes_->setZValue(FloorPlanView::OverlayLayer);
  view_->scene()->addItem(axes_);
  // The arrows run right and up from the origin, which is often a corner of the plan.
  const int room = static_cast<int>(PlanAxesItem::kArrowPixels) + 24;
  view_->setFitMargins(QMargins(0, room, room, 0));
  connect(view_, &FloorPlanView::clicked, this, &FloorPlanTools::handleClick);
  connect(view_, &FloorPlanView::hovered, this, [this](const QPointF&) { updatePreview(); });
  connect(plan_, &models::FloorPlanModel::changed, this, &FloorPlanTools::updateFromModel);
  auto* esc = new QShortcut(QKeySequence(Qt::Key_Escape), this, this, &FloorPlanTools::cancelShape);
  esc->setContext(Qt::WidgetWithChildrenShortcut);
  updateFromModel();
  setTool(Tool::Pan);
}

QWidget* FloorPlanTools::buildToolRow() {
  auto* bar = new QWidget(this);
  auto* row = new QHBoxLayout(bar);
  row->setContentsMargins(0, 0, 0, 0);
  auto* addFloorButton = new QPushButton(tr("Add floor\u2026"), bar);
  addFloorButton->setObjectName(QStringLiteral("addFloorButton"));
  addFloorButton->setToolTip(tr("Add another floor (site) to the project, with its own plan and survey"));
  connect(addFloorButton, &QPushButton::clicked, this, &FloorPlanTools::addFloor);
  row->addWidget(addFloorButton);
  auto* import = new QPushButton(tr("Import plan\u2026"), bar);
  import->setObjectName(QStringLiteral("importPlanButton"));
  import->setToolTip(models::PlanEditor::pdfSupported()
                         ? tr("A PNG or JPEG image, or the first page of a PDF")
                         : tr("A PNG or JPEG image (this build cannot read PDF: export the page as PNG)"));
  connect(import, &QPushButton::clicked, this, &FloorPlanTools::importPlan);
  row->addWidget(import);
  auto* geo = new QPushButton(tr("Geo-reference\u2026"), bar);
  geo->setObjectName(QStringLiteral("geoReferenceButton"));
  geo->setToolTip(tr("Latitude and longitude of the site origin and the bearing of +y, for GIS exports"));
  connect(geo, &QPushButton::clicked, this, &FloorPlanTools::editGeoReference);
  row->addWidget(geo);
  row->addSpacing(8);

  tools_ = new QButtonGroup(this);
  tools_->setExclusive(true);
  const struct {
    Tool tool;
    const char* name;
    QString text, tip;
  } defs[] = {
      {Tool::Pan, "toolPan", tr("Pan"), tr("Drag to pan, wheel to zoom, double-click to fit")},
      {Tool::Scale, "toolScale", tr("Scale"), tr("Click both ends of a long known distance, then type it")},
      {Tool::Origin, "toolOrigin", tr("Origin"), tr("Click the point that becomes x = 0, y = 0 (x right, y up)")},
      {Tool::Axis, "toolAxis", tr("Axis"),
       tr("After the origin: click a point along the site's +x axis (a long wall); the axes turn, nothing moves on the plan")},
      {Tool::Room, "toolRoom", tr("Room"), tr("Click the corners of a room; Finish (or click the first corner) closes it")},
      {Tool::Obstacle, "toolObstacle", tr("Obstacle"), tr("Click two opposite corners of a cabinet or wardrobe: its cells are not surveyed")},
  };
  for (const auto& d : defs) {
    auto* b = new QToolButton(bar);
    b->setObjectName(QString::fromLatin1(d.name));
    b->setText(d.text);
    b->setToolTip(d.tip);
    b->setCheckable(true);
    b->setToolButtonStyle(Qt::ToolButtonTextOnly);
    tools_->addButton(b, static_cast<int>(d.tool));
    row->addWidget(b);
  }
  connect(tools_, &QButtonGroup::idClicked, this, [this](int id) { setTool(static_cast<Tool>(id)); });
  row->addSpacing(8);

  QUndoStack* stack = project_->undoStack();
  // Short fixed labels keep the bar from jumping; the tool tip names the step.
  auto* undo = new QToolButton(bar);
  undo->setObjectName(QStringLiteral("undoButton"));
  undo->setText(tr("Undo"));
  undo->setEnabled(stack->canUndo());
  connect(undo, &QToolButton::clicked, stack, &QUndoStack::undo);
  connect(stack, &QUndoStack::canUndoChanged, undo, &QWidget::setEnabled);
  connect(stack, &QUndoStack::undoTextChanged, undo, [undo](const QString& t) { undo->setToolTip(tr("Undo %1").arg(t)); });
  auto* redo = new QToolButton(bar);
  redo->setObjectName(QStringLiteral("redoButton"));
  redo->setText(tr("Redo"));
  redo->setEnabled(stack->canRedo());
  connect(redo, &QToolButton::clicked, stack, &QUndoStack::redo);
  connect(stack, &QUndoStack::canRedoChanged, redo, &QWidget::setEnabled);
  connect(stack, &QUndoStack::redoTextChanged, redo, [redo](const QString& t) { redo->setToolTip(tr("Redo %1").arg(t)); });
  row->addWidget(undo);
  row->addWidget(redo);
  row->addSpacing(12);

  row->addWidget(new QLabel(tr("Grid:"), bar));
  cell_ = new QComboBox(bar);
  cell_->setObjectName(QStringLiteral("gridCellSelector"));
  cell_->addItem(tr("1 m (paper)"), 1.0);
  cell_->addItem(tr("0.5 m (bedroom)"), 0.5);
  cell_->addItem(tr("0.25 m"), 0.25);
  cell_->addItem(tr("2 m"), 2.0);
  cell_->setToolTip(tr("Survey grid cell size"));
  auto makeOffset = [bar](const QString& prefix) {
    auto* s = new QDoubleSpinBox(bar);
    s->setRange(-100.0, 100.0);
    s->setDecimals(2);
    s->setSingleStep(0.1);
    s->setPrefix(prefix);
    s->setSuffix(QStringLiteral(" m"));
    s->setKeyboardTracking(false);
    s->setToolTip(tr("Grid offset: where a cell corner lies, in site metres"));
    return s;
  };
  offsetX_ = makeOffset(tr("x "));
  offsetY_ = makeOffset(tr("y "));
  offsetX_->setObjectName(QStringLiteral("gridOffsetX"));
  offsetY_->setObjectName(QStringLiteral("gridOffsetY"));
  auto applyGrid = [this] {
    QString error;
    report(editor_->setGrid(cell_->currentData().toDouble(), {offsetX_->value(), offsetY_->value()}, &error), error);
  };
  connect(cell_, &QComboBox::currentIndexChanged, this, applyGrid);
  connect(offsetX_, &QDoubleSpinBox::valueChanged, this, applyGrid);
  connect(offsetY_, &QDoubleSpinBox::valueChanged, this, applyGrid);
  row->addWidget(cell_);
  row->addWidget(new QLabel(tr("offset"), bar));
  row->addWidget(offsetX_);
  row->addWidget(offsetY_);
  row->addSpacing(12);

  row->addWidget(new QLabel(tr("Plan:"), bar));
  planOpacity_ = new QSlider(Qt::Horizontal, bar);
  planOpacity_->setObjectName(QStringLiteral("planOpacity"));
  planOpacity_->setRange(0, 100);
  planOpacity_->setValue(100);
  planOpacity_->setFixedWidth(90);
  planOpacity_->setToolTip(tr("Opacity of the floor plan image"));
  connect(planOpacity_, &QSlider::valueChanged, this, [this](int v) { view_->setPlanOpacity(v / 100.0); });
  row->addWidget(planOpacity_);
  row->addStretch(1);
  return bar;
}

QWidget* FloorPlanTools::buildContextRow() {
  auto* bar = new QWidget(this);
  auto* row = new QHBoxLayout(bar);
  row->setContentsMargins(0, 0, 0, 0);
  // The tool's fields come first, so their place does not depend on the length of the instruction
  // after them (a second scale click used to move Apply under the mouse).
  help_ = new QLabel(bar);
  help_->setObjectName(QStringLiteral("toolHelp"));
  help_->setWordWrap(true);
  context_ = new QStackedWidget(bar);
  context_->addWidget(new QWidget(context_));

  auto* scale = new QWidget(context_);
  auto* srow = new QHBoxLayout(scale);
  srow->setContentsMargins(0, 0, 0, 0);
  srow->addWidget(new QLabel(tr("Distance:"), scale));
  distance_ = new QDoubleSpinBox(scale);
  distance_->setObjectName(QStringLiteral("scaleDistance"));
  // 0 is "not typed yet": Apply waits for the surveyor's measured distance, never a default.
  distance_->setRange(0.0, 10000.0);
  distance_->setDecimals(2);
  distance_->setSpecialValueText(tr("type it"));
  distance_->setValue(0.0);
  distance_->setSuffix(QStringLiteral(" m"));
  connect(distance_, &QDoubleSpinBox::valueChanged, this, &FloorPlanTools::updateScaleCheck);
  applyScale_ = new QPushButton(tr("Apply scale"), scale);
  applyScale_->setObjectName(QStringLiteral("applyScaleButton"));
  connect(applyScale_, &QPushButton::clicked, this, &FloorPlanTools::applyScale);
  scaleCheck_ = new QLabel(scale);
  scaleCheck_->setObjectName(QStringLiteral("scaleCheck"));
  srow->addWidget(distance_);
  srow->addWidget(applyScale_);
  srow->addWidget(scaleCheck_);
  context_->addWidget(scale);

  auto* room = new QWidget(context_);
  auto* rrow = new QHBoxLayout(room);
  rrow->setContentsMargins(0, 0, 0, 0);
  rrow->addWidget(new QLabel(tr("Name:"), room));
  roomName_ = new QLineEdit(room);
  roomName_->setObjectName(QStringLiteral("roomName"));
  roomName_->setMaximumWidth(180);
  connect(roomName_, &QLineEdit::returnPressed, this, &FloorPlanTools::finishShape);
  finish_ = new QPushButton(tr("Finish room"), room);
  finish_->setObjectName(QStringLiteral("finishRoomButton"));
  connect(finish_, &QPushButton::clicked, this, &FloorPlanTools::finishShape);
  auto* cancel = new QPushButton(tr("Cancel"), room);
  connect(cancel, &QPushButton::clicked, this, &FloorPlanTools::cancelShape);
  rrow->addWidget(roomName_);
  rrow->addWidget(finish_);
  rrow->addWidget(cancel);
  context_->addWidget(room);
  // As wide as its current page, so the instruction follows right after the fields.
  context_->setSizePolicy(QSizePolicy::Maximum, QSizePolicy::Preferred);
  row->addWidget(context_);
  row->addWidget(help_, 1);
  scaleLabel_ = new QLabel(bar);
  scaleLabel_->setObjectName(QStringLiteral("scaleLabel"));
  row->addWidget(scaleLabel_);
  return bar;
}

void FloorPlanTools::setTool(Tool tool) {
  tool_ = tool;
  points_.clear();
  if (QAbstractButton* b = tools_->button(static_cast<int>(tool))) b->setChecked(true);
  // The hand drag only for Pan, so a slightly moving click of a drawing tool is not lost as a pan.
  view_->setDragMode(tool == Tool::Pan ? QGraphicsView::ScrollHandDrag : QGraphicsView::NoDrag);
  view_->viewport()->setCursor(tool == Tool::Pan ? Qt::OpenHandCursor : Qt::CrossCursor);
  context_->setCurrentIndex(tool == Tool::Scale ? ScaleContext : tool == Tool::Room ? RoomContext : NoContext);
  // Only the current page counts for the width, so the instruction follows right after its fields.
  for (int i = 0; i < context_->count(); ++i)
    context_->widget(i)->setSizePolicy(i == context_->currentIndex() ? QSizePolicy::Preferred : QSizePolicy::Ignored,
                                       QSizePolicy::Preferred);
  context_->updateGeometry();
  // Lay out now, not at the next event: the tool's buttons must have their size at once.
  if (QLayout* l = context_->parentWidget()->layout()) l->activate();
  if (tool == Tool::Room) roomName_->setText(editor_->nextRoomName());
  help_->setStyleSheet(QString());
  help_->setText(instructions());
  updateScaleCheck();
  updatePreview();
}

QString FloorPlanTools::instructions() const {
  switch (tool_) {
    case Tool::Pan: return tr("Drag to pan, wheel to zoom, double-click to fit.");
    case Tool::Scale:
      return points_.size() < 2 ? tr("Scale: click point %1 of 2 at the ends of a long wall or corridor.")
                                      .arg(points_.size() + 1)
                                : tr("Scale: type the measured distance and apply.");
    case Tool::Origin: return tr("Origin: click the point that becomes x = 0, y = 0.");
    case Tool::Axis: return tr("Axis: click a point in the direction the site's +x axis runs from the origin.");
    case Tool::Room:
      return tr("Room: %n corner(s) placed; click the first corner or Finish to close.", nullptr,
                static_cast<int>(points_.size()));
    case Tool::Obstacle:
      return points_.empty() ? tr("Obstacle: click one corner.") : tr("Obstacle: click the opposite corner.");
  }
  return {};
}

void FloorPlanTools::handleClick(const QPointF& site) {
  switch (tool_) {
    case Tool::Pan: return;
    case Tool::Scale:
      if (points_.size() >= 2) points_.clear();
      if (points_.empty()) distance_->setValue(0.0);  // a new reference: its distance is typed anew
      points_ << site;
      break;
    case Tool::Origin: {
      QString error;
      report(editor_->setOrigin(plan_->siteToPixel(site), &error), error);
      break;
    }
    case Tool::Axis: {
      QString error;
      const bool ok = editor_->setAxis(plan_->siteToPixel(site), &error);
      report(ok, error);
      if (ok) view_->fitSite();  // the plan turned under the axes
      break;
    }
    case Tool::Room: {
      // Closing on the first corner: within 10 screen pixels of it.
      const double tol = 10.0 / std::max(1e-9, view_->pixelsPerMetre());
      if (points_.size() >= 3 && QLineF(points_.front(), site).length() < tol) {
        finishShape();
        return;
      }
      points_ << site;
      break;
    }
    case Tool::Obstacle:
      points_ << site;
      if (points_.size() == 2) {
        const QRectF r = QRectF(points_[0], points_[1]).normalized();
        points_.clear();
        QString error;
        report(editor_->addObstacle(QPolygonF(r), &error), error);
      }
      break;
  }
  help_->setText(instructions());
  updateScaleCheck();
  updatePreview();
}

void FloorPlanTools::applyScale() {
  if (points_.size() != 2) {
    report(false, tr("Click the two ends of the reference first."));
    return;
  }
  if (!(distance_->value() > 0.0)) {
    report(false, tr("Type the measured distance between the two points first."));
    return;
  }
  QString error;
  const bool ok = editor_->setScale(plan_->siteToPixel(points_[0]), plan_->siteToPixel(points_[1]), distance_->value(),
                                    &error);
  if (ok) points_.clear();
  report(ok, error);
  updateScaleCheck();
  updatePreview();
}

void FloorPlanTools::finishShape() {
  if (tool_ != Tool::Room) return;
  QString error;
  const bool ok = editor_->addRoom(roomName_->text(), QPolygonF(points_), &error);
  if (ok) {
    points_.clear();
    roomName_->setText(editor_->nextRoomName());
  }
  report(ok, error);
  updatePreview();
}

void FloorPlanTools::cancelShape() {
  points_.clear();
  help_->setText(instructions());
  updateScaleCheck();
  updatePreview();
}

void FloorPlanTools::editGeoReference() {
  const lodestone::SiteData* sd = project_->currentSite();
  if (!sd) return;
  GeoReferenceDialog dialog(QString::fromStdString(sd->site.name), sd->site.geo, this);
  if (dialog.exec() != QDialog::Accepted) return;
  QString error;
  report(editor_->setGeoReference(dialog.geoReference(), &error), error);
}

void FloorPlanTools::report(bool ok, const QString& error) {
  if (ok) {
    help_->setStyleSheet(QString());
    help_->setText(instructions());
    return;
  }
  help_->setStyleSheet(QStringLiteral("color: #b00020;"));
  help_->setText(error);
  emit failed(error);
}

void FloorPlanTools::updateScaleCheck() {
  const bool ready = tool_ == Tool::Scale && points_.size() == 2;
  applyScale_->setEnabled(ready && distance_->value() > 0.0);
  if (!ready) {
    scaleCheck_->setText(QString());
    return;
  }
  if (!(distance_->value() > 0.0)) {
    scaleCheck_->setStyleSheet(QString());
    scaleCheck_->setText(tr("Type the measured distance between the two points."));
    return;
  }
  const QPointF a = plan_->siteToPixel(points_[0]), b = plan_->siteToPixel(points_[1]);
  const lodestone::ScaleCheck c = editor_->checkScale(a, b, distance_->value());
  if (!(c.metres_per_pixel > 0.0)) {
    scaleCheck_->setStyleSheet(QStringLiteral("color: #b00020;"));
    scaleCheck_->setText(tr("The two points are less than a pixel apart."));
    return;
  }
  QString text = tr("%1 px \u2192 %2 m/px")
                     .arg(QLocale().toString(c.length_px, 'f', 0))
                     .arg(QLocale().toString(c.metres_per_pixel, 'g', 4));
  if (c.short_reference()) {
    QStringList why;
    if (c.shorter_than_5m) why << tr("under 5 m");
    if (c.shorter_than_10pct)
      why << tr("%1 % of the plan width").arg(QLocale().toString(c.plan_fraction * 100.0, 'f', 0));
    text += tr(" \u2014 short reference (%1): one pixel of click error is %2 % of the scale; use a long wall.")
                .arg(why.join(tr(", ")))
                .arg(QLocale().toString(c.click_error_fraction * 100.0, 'f', 1));
    scaleCheck_->setStyleSheet(QStringLiteral("color: #b35900; font-weight: bold;"));
  } else {
    scaleCheck_->setStyleSheet(QString());
  }
  scaleCheck_->setText(text);
}

void FloorPlanTools::updatePreview() {
  QPainterPath path;
  if (!points_.isEmpty()) {
    QPolygonF line;
    for (const QPointF& p : points_) line << FloorPlanView::toScene(p);
    const QPointF mouse = view_->mapToScene(view_->viewport()->mapFromGlobal(QCursor::pos()));
    const bool rubber = view_->viewport()->underMouse() && (tool_ == Tool::Room || tool_ == Tool::Obstacle ||
                                                            (tool_ == Tool::Scale && points_.size() == 1));
    if (tool_ == Tool::Obstacle) {
      if (rubber) path.addRect(QRectF(line.front(), mouse).normalized());
    } else {
      if (rubber) line << mouse;
      path.addPolygon(line);
    }
    const double r = 4.0 / std::max(1e-9, view_->pixelsPerMetre());
    for (const QPointF& p : points_) path.addEllipse(FloorPlanView::toScene(p), r, r);
  }
  preview_->setPath(path);
}

void FloorPlanTools::updateFromModel() {
  {
    const QSignalBlocker b0(cell_), b1(offsetX_), b2(offsetY_);
    const double cell = plan_->gridCellSize();
    int i = cell_->findData(cell);
    if (i < 0) {
      cell_->addItem(tr("%1 m").arg(cell), cell);
      i = cell_->count() - 1;
    }
    cell_->setCurrentIndex(i);
    offsetX_->setValue(plan_->gridOrigin().x());
    offsetY_->setValue(plan_->gridOrigin().y());
  }
  const bool hasSite = project_->currentSite() != nullptr;
  const bool needsScale = plan_->hasPlanImage() && !plan_->isScaled();
  if (plan_->isScaled())
    scaleLabel_->setText(tr("Plan scale: %1 m/px (%2 px/m)")
                             .arg(QLocale().toString(plan_->metresPerPixel(), 'g', 4))
                             .arg(QLocale().toString(1.0 / plan_->metresPerPixel(), 'f', 1)));
  else
    scaleLabel_->setText(plan_->hasPlanImage() ? tr("<b>Scale not set</b>: use Scale before drawing")
                                               : tr("No plan image"));
  tools_->button(static_cast<int>(Tool::Scale))->setEnabled(hasSite && plan_->hasPlanImage());
  axes_->setVisible(hasSite && (plan_->isScaled() || !plan_->hasPlanImage()));
  for (Tool t : {Tool::Origin, Tool::Axis, Tool::Room, Tool::Obstacle}) {
    QAbstractButton* b = tools_->button(static_cast<int>(t));
    b->setEnabled(hasSite && !needsScale);
  }
  if (!tools_->checkedButton() || !tools_->checkedButton()->isEnabled()) setTool(Tool::Pan);
}

void FloorPlanTools::importPlan() {
  const QString path =
      QFileDialog::getOpenFileName(this, tr("Import floor plan"), QString(), models::PlanEditor::importFileFilter());
  if (!path.isEmpty()) importPlanFile(path);
}

bool FloorPlanTools::importPlanFile(const QString& path) {
  QString error;
  const bool ok = editor_->importPlan(path, &error);
  report(ok, error);
  if (ok && !plan_->isScaled()) setTool(Tool::Scale);
  view_->fitSite();
  return ok;
}

}  // namespace lodestone::app
