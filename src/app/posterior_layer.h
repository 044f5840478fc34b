// PosteriorLayer: the live localization drawn into a FloorPlanView's scene: the posterior cells,
// the k best cells, the estimate with its trail and 95 % ellipse, and the true position when known.
#pragma once

#include <QObject>
#include <QPixmap>
#include <QPointer>

class QGraphicsEllipseItem;
class QGraphicsItem;
class QGraphicsLineItem;
class QGraphicsPathItem;
class QGraphicsPixmapItem;

namespace lodestone::models {
class LiveLocalizationModel;
}

namespace lodestone::app {

class FloorPlanView;

class PosteriorLayer : public QObject {
  Q_OBJECT

 public:
  // Adds its items to view's scene; they follow model's updated() and never compute anything.
  PosteriorLayer(models::LiveLocalizationModel* model, FloorPlanView* view, QObject* parent = nullptr);
  ~PosteriorLayer() override;

  const QGraphicsPixmapItem* posteriorItem() const { return posterior_; }
  const QGraphicsItem* estimateMarker() const { return estimate_; }
  const QGraphicsItem* truthMarker() const { return truth_; }
  const QGraphicsPathItem* trailItem() const { return trail_; }  // one element per trail point
  const QGraphicsPathItem* truthTrailItem() const { return truthTrail_; }
  const QGraphicsEllipseItem* ellipseItem() const { return ellipse_; }
  const QGraphicsPathItem* kBestItem() const { return kBest_; }

  // The symbols as small pictures, for a legend beside the plan.
  enum class Symbol { Estimate, Truth, Trail, TruthTrail, Ellipse, KBest };
  static QPixmap symbol(Symbol s, int size);

 private:
  void refresh();

  models::LiveLocalizationModel* model_;
  QPointer<FloorPlanView> view_;  // at shutdown the view (and its scene) may go first
  QGraphicsPixmapItem* posterior_;
  QGraphicsPathItem* kBest_;
  QGraphicsPathItem* kBestHalo_;
  QGraphicsPathItem* trail_;      // a faint line joining the recent estimates in time order
  QGraphicsItem* dots_;           // the recent estimates, fading with age
  QGraphicsPathItem* truthTrail_;
  QGraphicsEllipseItem* ellipse_;
  QGraphicsLineItem* errorLine_;
  QGraphicsItem* truth_;
  QGraphicsItem* estimate_;
};

}  // namespace lodestone::app
