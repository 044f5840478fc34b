// PlanAxesItem: two arrows with their axis names, painted in screen pixels at the site origin.
#include "plan_axes_item.h"

#include <QCoreApplication>
#include <QFontMetricsF>
#include <QPainter>
#include <QPainterPath>

namespace lodestone::app {

namespace {

// An arrow from (0, 0) to `tip` with a filled head, in the item's (screen pixel, y down) space.
void drawArrow(QPainter* p, const QPointF& tip, const QColor& colour) {
  const QLineF shaft(QPointF(0, 0), tip);
  const QPointF unit = (tip - QPointF(0, 0)) / shaft.length();
  const QPointF normal(-unit.y(), unit.x());
  QPainterPath head;
  head.moveTo(tip);
  head.lineTo(tip - 10 * unit + 4.5 * normal);
  head.lineTo(tip - 10 * unit - 4.5 * normal);
  head.closeSubpath();
  p->setPen(QPen(QColor(255, 255, 255, 220), 5.0, Qt::SolidLine, Qt::RoundCap));  // halo over any plan
  p->drawLine(QLineF(QPointF(0, 0), tip - 8 * unit));
  p->setPen(QPen(colour, 2.2, Qt::SolidLine, Qt::RoundCap));
  p->drawLine(QLineF(QPointF(0, 0), tip - 8 * unit));
  p->setPen(QPen(QColor(255, 255, 255, 220), 1.5));
  p->setBrush(colour);
  p->drawPath(head);
}

}  // namespace

PlanAxesItem::PlanAxesItem() {
  setFlag(QGraphicsItem::ItemIgnoresTransformations);
  setToolTip(QCoreApplication::translate("PlanAxesItem", "Site origin (x = 0, y = 0) and axes"));
}

QRectF PlanAxesItem::boundingRect() const { return QRectF(-12, -kArrowPixels - 22, kArrowPixels + 34, kArrowPixels + 34); }

void PlanAxesItem::paint(QPainter* p, const QStyleOptionGraphicsItem*, QWidget*) {
  p->save();
  p->setRenderHint(QPainter::Antialiasing);
  const QColor xColour(200, 30, 45), yColour(20, 130, 60);
  drawArrow(p, QPointF(kArrowPixels, 0), xColour);
  drawArrow(p, QPointF(0, -kArrowPixels), yColour);
  p->setPen(QPen(QColor(20, 20, 20), 1.5));
  p->setBrush(QColor(255, 255, 255));
  p->drawEllipse(QPointF(0, 0), 4.0, 4.0);
  QFont f = p->font();
  f.setBold(true);
  p->setFont(f);
  const QFontMetricsF fm(f);
  const auto label = [&](const QString& text, const QPointF& at, const QColor& colour) {
    const QRectF r(at.x(), at.y() - fm.ascent(), fm.horizontalAdvance(text), fm.height());
    p->setPen(Qt::NoPen);
    p->setBrush(QColor(255, 255, 255, 210));
    p->drawRoundedRect(r.adjusted(-2, -1, 2, 1), 3, 3);
    p->setPen(colour);
    p->drawText(at, text);
  };
  label(QCoreApplication::translate("PlanAxesItem", "x"), QPointF(kArrowPixels + 5, 5), xColour);
  label(QCoreApplication::translate("PlanAxesItem", "y"), QPointF(-4, -kArrowPixels - 6), yColour);
  p->restore();
}

}  // namespace lodestone::app
