// FloorPlanView: the floor plan canvas. Draws the plan image (or the room outlines), the heatmap
// image scaled to site metres, room names, slashes over unsurveyed cells (the paper's Figure 7)
// and a scale bar; zooms with the wheel and pans by dragging. Scene units are metres with y
// flipped (scene y = -site y), because QGraphicsView's y grows downwards.
#pragma once

#include <optional>

#include <QGraphicsView>
#include <QList>
#include <QMargins>
#include <QPointF>

class QGraphicsItem;
class QGraphicsPixmapItem;
class QGraphicsEllipseItem;
class QGraphicsPathItem;

namespace lodestone::models {
class FloorPlanModel;
class HeatmapModel;
}  // namespace lodestone::models

namespace lodestone::app {

class FloorPlanView : public QGraphicsView {
  Q_OBJECT

 public:
  // Scene z-values of the view's own layers; pages stack their overlays between or above them.
  enum Layer { PlanLayer = 0, HeatmapLayer = 1, SlashLayer = 2, WallLayer = 3, LabelLayer = 4, HighlightLayer = 5,
               OverlayLayer = 10 };

  // heatmap may be nullptr: a page that draws its own cell layer (the Localize page's posterior)
  // then gets the plan, the walls and the unsurveyed cells, without field colours or fingerprint dots.
  FloorPlanView(models::FloorPlanModel* plan, models::HeatmapModel* heatmap, QWidget* parent = nullptr);

  static QPointF toScene(const QPointF& site) { return {site.x(), -site.y()}; }
  static QPointF toSite(const QPointF& scene) { return {scene.x(), -scene.y()}; }

  QGraphicsPixmapItem* heatmapItem() const { return heatmap_item_; }
  const QGraphicsPathItem* fingerprintMarkers() const { return points_; }
  // Marks one position (a selected fingerprint) and scrolls it into view; nullopt clears it.
  void setHighlight(const std::optional<QPointF>& site);
  double pixelsPerMetre() const;
  // Display settings a surveyor changes while working: how much of the plan image shows through,
  // how opaque the field map is, and whether the measured positions are marked.
  void setPlanOpacity(double opacity);
  void setMapOpacity(double opacity);
  void setPointsVisible(bool on);
  bool pointsVisible() const { return points_visible_; }
  // The Figure 7 slashes over grid cells with no fingerprint. The Survey page turns them off: there
  // an empty cell is work to do, drawn by its own cell layer, not a place that was left out.
  void setUnsurveyedSlashesVisible(bool on);
  double mapOpacity() const { return map_opacity_; }
  // Extra room (screen pixels) fitSite() leaves around the site for a page's overlays that stick
  // out of it, such as the Floor plan page's axis arrows at the origin. None by default.
  void setFitMargins(const QMargins& pixels) { fit_margins_ = pixels; }

 public slots:
  void fitSite();  // shows the whole site; the view keeps fitting on resize until the user zooms

 signals:
  void hovered(const QPointF& site);  // site metres under the mouse
  void clicked(const QPointF& site);  // a left click that did not pan the plan

 protected:
  void wheelEvent(QWheelEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void mouseDoubleClickEvent(QMouseEvent* event) override;
  void resizeEvent(QResizeEvent* event) override;
  void drawForeground(QPainter* painter, const QRectF& rect) override;

 private:
  void rebuildPlan();
  void updateHeatmap();

  models::FloorPlanModel* plan_;
  models::HeatmapModel* heatmap_;
  QList<QGraphicsItem*> plan_items_;  // everything rebuildPlan() made
  QGraphicsPixmapItem* heatmap_item_ = nullptr;
  QGraphicsPathItem* points_ = nullptr;  // fingerprint positions, owned by plan_items_
  QGraphicsEllipseItem* highlight_ = nullptr;
  QGraphicsPixmapItem* plan_image_ = nullptr;   // owned by plan_items_
  QGraphicsPathItem* changed_ = nullptr;        // difference map: cells above the threshold
  double plan_opacity_ = 1.0;
  double map_opacity_ = -1.0;                   // < 0: the default (0.75 over a plan image)
  bool points_visible_ = true;
  bool slashes_visible_ = true;
  bool auto_fit_ = true;
  QMargins fit_margins_;
  std::optional<QPoint> press_;  // where a left button went down, to tell a click from a pan
};

}  // namespace lodestone::app
