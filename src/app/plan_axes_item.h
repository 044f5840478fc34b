// PlanAxesItem: the site's x/y arrow pair drawn at the origin of the Floor plan page, so the
// surveyor sees where x = 0, y = 0 is and which way the axes run over the (possibly turned) plan.
// A fixed size on screen at every zoom (it ignores the view's scale), in scene coordinates of
// FloorPlanView (metres, y flipped), where site +x is always right and +y up.
#pragma once

#include <QGraphicsItem>

namespace lodestone::app {

class PlanAxesItem : public QGraphicsItem {
 public:
  static constexpr double kArrowPixels = 46.0;  // length of each arrow on screen

  PlanAxesItem();
  QRectF boundingRect() const override;
  void paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget* widget) override;
};

}  // namespace lodestone::app
