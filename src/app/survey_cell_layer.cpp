// SurveyCellLayer: painting of cell states, the selection and the walk over the floor plan.
#include "survey_cell_layer.h"

#include <QFont>
#include <QPainter>
#include <QPen>

#include "floor_plan_view.h"
#include "survey_model.h"

namespace lodestone::app {

using State = models::SurveyModel::CellState;

namespace {
QPen cosmetic(const QColor& c, double w) {
  QPen p(c, w);
  p.setCosmetic(true);
  return p;
}
}  // namespace

SurveyCellLayer::SurveyCellLayer(models::SurveyModel* model, QGraphicsItem* parent)
    : QGraphicsObject(parent), model_(model) {
  // Above the walls, below the room names: a fully surveyed site still reads "Kitchen", not a
  // kitchen-shaped block of cell outlines.
  setZValue(static_cast<double>(FloorPlanView::WallLayer) + 0.5);
  setAcceptedMouseButtons(Qt::NoButton);  // clicks go to the view (FloorPlanView::clicked)
  connect(model_, &QAbstractItemModel::modelReset, this, &SurveyCellLayer::refresh);
  connect(model_, &QAbstractItemModel::dataChanged, this, [this] { update(); });
  connect(model_, &models::SurveyModel::selectionChanged, this, [this] { update(); });
  refresh();
}

QRectF SurveyCellLayer::cellRect(int row) const {
  const double s = model_->cellSize();
  const QPointF c = FloorPlanView::toScene(model_->centreOf(row));
  return {c.x() - s / 2, c.y() - s / 2, s, s};
}

void SurveyCellLayer::refresh() {
  prepareGeometryChange();
  QRectF b;
  for (int r = 0; r < model_->rowCount(); ++r) b = b.united(cellRect(r));
  for (const QPointF& p : walk_) b = b.united(QRectF(FloorPlanView::toScene(p), QSizeF(0.01, 0.01)));
  for (const QPointF& p : suggestions_) b = b.united(QRectF(FloorPlanView::toScene(p), QSizeF(0.01, 0.01)));
  bounds_ = b.adjusted(-0.5, -0.5, 0.5, 0.5);
  update();
}

void SurveyCellLayer::setWalk(const QList<QPointF>& waypoints) {
  walk_ = waypoints;
  refresh();
}

void SurveyCellLayer::setSuggestions(const QList<QPointF>& cells) {
  if (cells == suggestions_) return;
  suggestions_ = cells;
  refresh();
}

QRectF SurveyCellLayer::boundingRect() const { return bounds_; }

void SurveyCellLayer::paint(QPainter* painter, const QStyleOptionGraphicsItem*, QWidget*) {
  const double s = model_->cellSize();
  for (int r = 0; r < model_->rowCount(); ++r) {
    const QRectF rect = cellRect(r).adjusted(s * 0.06, s * 0.06, -s * 0.06, -s * 0.06);
    switch (model_->stateOf(r)) {
      case State::Empty:
        painter->setPen(cosmetic(QColor(120, 120, 120, 110), 1.0));
        painter->setBrush(Qt::NoBrush);
        painter->drawRect(rect);
        break;
      case State::Capturing:
        painter->setPen(cosmetic(QColor(200, 150, 0), 2.5));
        painter->setBrush(QColor(255, 215, 0, 150));
        painter->drawRect(rect);
        break;
      case State::Done:
        painter->setPen(cosmetic(QColor(20, 140, 60), 2.0));
        painter->setBrush(Qt::NoBrush);
        painter->drawRect(rect);
        break;
      case State::Warned: {
        painter->setPen(cosmetic(QColor(230, 110, 0), 2.5));
        painter->setBrush(Qt::NoBrush);
        painter->drawRect(rect);
        // A "!" in the corner, sized to the cell, so it scales with zoom like the cell does.
        const QRectF mark(rect.right() - s * 0.32, rect.top(), s * 0.32, s * 0.32);
        painter->setPen(Qt::NoPen);
        painter->setBrush(QColor(230, 110, 0));
        painter->drawEllipse(mark);
        painter->setPen(cosmetic(Qt::white, 2.0));
        const QPointF c = mark.center();
        painter->drawLine(QPointF(c.x(), c.y() - s * 0.09), QPointF(c.x(), c.y() + s * 0.03));
        painter->drawPoint(QPointF(c.x(), c.y() + s * 0.08));
        break;
      }
    }
  }
  if (model_->selectedRow() >= 0) {
    painter->setPen(cosmetic(QColor(30, 90, 220), 3.0));
    painter->setBrush(Qt::NoBrush);
    painter->drawRect(cellRect(model_->selectedRow()));
  }
  // Suggested cells: a dashed ring with the rank inside, sized to the cell so it zooms with it.
  for (int i = 0; i < suggestions_.size(); ++i) {
    const QPointF c = FloorPlanView::toScene(suggestions_[i]);
    const double r = (s > 0 ? s : 1.0) * 0.42;
    QPen ring = cosmetic(QColor(150, 40, 190), 2.5);
    ring.setStyle(Qt::DashLine);
    painter->setPen(ring);
    painter->setBrush(QColor(150, 40, 190, 40));
    painter->drawEllipse(c, r, r);
    QFont f = painter->font();
    f.setPixelSize(64);  // drawn in a 64-unit box scaled to the ring: text size follows the zoom
    f.setBold(true);
    painter->save();
    painter->translate(c);
    painter->scale(r / 40.0, r / 40.0);
    painter->setFont(f);
    painter->setPen(QColor(110, 20, 150));
    painter->drawText(QRectF(-40, -40, 80, 80), Qt::AlignCenter, QString::number(i + 1));
    painter->restore();
  }
  if (!walk_.isEmpty()) {
    QPolygonF line;
    for (const QPointF& p : walk_) line << FloorPlanView::toScene(p);
    painter->setPen(cosmetic(QColor(30, 90, 220), 2.0));
    painter->drawPolyline(line);
    painter->setBrush(QColor(30, 90, 220));
    const double d = s > 0 ? s * 0.12 : 0.1;
    for (const QPointF& p : line) painter->drawEllipse(p, d, d);
  }
}

}  // namespace lodestone::app
