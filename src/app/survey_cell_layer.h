// SurveyCellLayer: the Survey page's overlay on FloorPlanView. Outlines every reachable cell by its
// state (grey empty, yellow capturing, green done, orange warned with a "!"), frames the selected
// cell, draws the waypoints of the walk being recorded and rings the suggested next cells (survey
// guidance) with their rank. Done cells are not filled, so the
// heatmap colour of each captured cell stays visible.
#pragma once

#include <QGraphicsObject>
#include <QList>
#include <QPointF>

namespace lodestone::models {
class SurveyModel;
}

namespace lodestone::app {

class SurveyCellLayer : public QGraphicsObject {
  Q_OBJECT

 public:
  explicit SurveyCellLayer(models::SurveyModel* model, QGraphicsItem* parent = nullptr);

  QRectF boundingRect() const override;
  void paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget* widget) override;
  // Site positions of the walk's waypoints, in order (empty: no walk).
  void setWalk(const QList<QPointF>& waypoints);
  // Site positions of the suggested next cells, best first (empty: none shown).
  void setSuggestions(const QList<QPointF>& cells);
  const QList<QPointF>& suggestions() const { return suggestions_; }

 private:
  void refresh();
  QRectF cellRect(int row) const;  // scene coordinates (y flipped)

  models::SurveyModel* model_;
  QRectF bounds_;
  QList<QPointF> walk_;
  QList<QPointF> suggestions_;
};

}  // namespace lodestone::app
