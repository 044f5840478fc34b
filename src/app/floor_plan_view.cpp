// FloorPlanView: builds scene items from FloorPlanModel and HeatmapModel (never computes a metric
// itself) and handles zoom, pan, fit and the scale bar overlay.
#include "floor_plan_view.h"

#include <algorithm>
#include <cmath>

#include <QGraphicsEllipseItem>
#include <QGraphicsPathItem>
#include <QGraphicsPixmapItem>
#include <QGraphicsPolygonItem>
#include <QApplication>
#include <QMouseEvent>
#include <QPainter>
#include <QWheelEvent>

#include "floor_plan_model.h"
#include "heatmap_model.h"

namespace lodestone::app {

namespace {

constexpr double kMinPixelsPerMetre = 4.0;
constexpr double kMaxPixelsPerMetre = 2000.0;

QPolygonF flipped(const QPolygonF& site) {
  QPolygonF out;
  out.reserve(site.size());
  for (const QPointF& p : site) out << FloorPlanView::toScene(p);
  return out;
}

QRectF flipped(const QRectF& site) { return {site.left(), -site.bottom(), site.width(), site.height()}; }

QPen cosmeticPen(const QColor& c, double width, Qt::PenStyle style = Qt::SolidLine) {
  QPen pen(c, width, style);
  pen.setCosmetic(true);  // width in screen pixels at any zoom
  return pen;
}

// A room name on a translucent plate; stays the same size on screen at any zoom.
class RoomLabel : public QGraphicsItem {
 public:
  RoomLabel(const QString& text, const QFont& font) : text_(text), font_(font) {
    setFlag(ItemIgnoresTransformations);
    const QFontMetricsF fm(font_);
    box_ = QRectF(0, 0, fm.horizontalAdvance(text_) + 8, fm.height() + 2);
    box_.moveCenter(QPointF(0, 0));
  }
  QRectF boundingRect() const override { return box_; }
  void paint(QPainter* p, const QStyleOptionGraphicsItem*, QWidget*) override {
    p->setRenderHint(QPainter::Antialiasing);
    p->setPen(Qt::NoPen);
    p->setBrush(QColor(255, 255, 255, 200));
    p->drawRoundedRect(box_, 3, 3);
    p->setPen(QColor(20, 20, 20));
    p->setFont(font_);
    p->drawText(box_, Qt::AlignCenter, text_);
  }

 private:
  QString text_;
  QFont font_;
  QRectF box_;
};

double niceLength(double metres) {
  const double mag = std::pow(10.0, std::floor(std::log10(metres)));
  for (double m : {1.0, 2.0, 5.0})
    if (m * mag >= metres) return m * mag;
  return 10.0 * mag;
}

}  // namespace

FloorPlanView::FloorPlanView(models::FloorPlanModel* plan, models::HeatmapModel* heatmap, QWidget* parent)
    : QGraphicsView(parent), plan_(plan), heatmap_(heatmap) {
  setScene(new QGraphicsScene(this));
  setObjectName(QStringLiteral("floorPlanView"));
  setBackgroundBrush(QColor(250, 250, 250));
  setRenderHint(QPainter::Antialiasing);
  setDragMode(QGraphicsView::ScrollHandDrag);
  // Panning is by dragging; scroll bars would only take room from the plan.
  setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  setVerticalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  setTransformationAnchor(QGraphicsView::AnchorUnderMouse);
  setResizeAnchor(QGraphicsView::AnchorViewCenter);
  setViewportUpdateMode(QGraphicsView::FullViewportUpdate);  // the scale bar is drawn in viewport space
  viewport()->setMouseTracking(true);
  heatmap_item_ = scene()->addPixmap(QPixmap());
  heatmap_item_->setZValue(HeatmapLayer);
  changed_ = scene()->addPath(QPainterPath(), cosmeticPen(QColor(220, 20, 60), 2.5));
  changed_->setZValue(HighlightLayer);
  connect(plan_, &models::FloorPlanModel::changed, this, &FloorPlanView::rebuildPlan);
  if (heatmap_) connect(heatmap_, &models::HeatmapModel::changed, this, &FloorPlanView::updateHeatmap);
  rebuildPlan();
}

void FloorPlanView::rebuildPlan() {
  setHighlight(std::nullopt);
  points_ = nullptr;
  plan_image_ = nullptr;
  qDeleteAll(plan_items_);
  plan_items_.clear();
  // Top-level items (not a group) so each layer's z-value orders it against the heatmap.
  auto add = [this](QGraphicsItem* item, int layer) {
    item->setZValue(layer);
    scene()->addItem(item);
    plan_items_ << item;
  };

  if (plan_->hasPlanImage()) {
    auto* img = new QGraphicsPixmapItem(QPixmap::fromImage(plan_->planImage()));
    img->setTransform(plan_->pixelToSite() * QTransform::fromScale(1, -1));
    img->setTransformationMode(Qt::SmoothTransformation);
    img->setOpacity(plan_opacity_);
    add(img, PlanLayer);
    plan_image_ = img;
  }
  // Unsurveyed cells: a light fill and a slash, as in the paper's Figure 7.
  QPainterPath slashes, cells;
  for (const QRectF& c : slashes_visible_ ? plan_->unsurveyedCells() : QList<QRectF>{}) {
    const QRectF r = flipped(c);
    cells.addRect(r);
    slashes.moveTo(r.bottomLeft());
    slashes.lineTo(r.topRight());
  }
  auto* fill = new QGraphicsPathItem(cells);
  fill->setPen(cosmeticPen(QColor(150, 150, 150), 0.8));
  fill->setBrush(QColor(225, 225, 225, 160));
  add(fill, SlashLayer);
  auto* slash = new QGraphicsPathItem(slashes);
  slash->setPen(cosmeticPen(QColor(60, 60, 60), 1.4));
  add(slash, SlashLayer);

  // Where the fingerprints were measured: shown over an interpolated map, which hides the cells.
  QPainterPath dots;
  const double dot = std::clamp(plan_->gridCellSize() * 0.06, 0.03, 0.15);
  for (const QPointF& p : plan_->fingerprintPositions()) dots.addEllipse(toScene(p), dot, dot);
  points_ = new QGraphicsPathItem(dots);
  points_->setPen(cosmeticPen(QColor(30, 30, 30), 0.8));
  points_->setBrush(QColor(255, 255, 255, 200));
  add(points_, WallLayer);

  for (const QPolygonF& o : plan_->obstacles()) {
    auto* item = new QGraphicsPolygonItem(flipped(o));
    item->setPen(cosmeticPen(QColor(90, 90, 90), 1.0, Qt::DashLine));
    add(item, WallLayer);
  }
  // Without a plan image the rooms are the plan: draw them as walls.
  const double wall = plan_->hasPlanImage() ? 1.2 : 2.2;
  QFont labelFont = font();
  labelFont.setPointSizeF(std::max(7.0, labelFont.pointSizeF() * 0.9));
  for (const auto& room : plan_->rooms()) {
    auto* item = new QGraphicsPolygonItem(flipped(room.outline));
    item->setPen(cosmeticPen(QColor(25, 25, 25), wall));
    item->setToolTip(room.name);
    add(item, WallLayer);
    auto* label = new RoomLabel(room.name, labelFont);
    label->setPos(toScene(room.labelPosition));
    add(label, LabelLayer);
  }
  const QRectF b = flipped(plan_->bounds());
  scene()->setSceneRect(b.isEmpty() ? QRectF(-5, -5, 10, 10) : b.adjusted(-5, -5, 5, 5));
  if (auto_fit_) fitSite();
  updateHeatmap();
}

void FloorPlanView::updateHeatmap() {
  if (!heatmap_) {
    heatmap_item_->setVisible(false);
    if (points_) points_->setVisible(false);  // the page's own layer draws the cells
    return;
  }
  if (points_) points_->setVisible(points_visible_);
  QPainterPath changedCells;
  for (const QRectF& c : heatmap_->changedCells()) changedCells.addRect(flipped(c));
  for (const auto& r : heatmap_->changeRegions())
    changedCells.addEllipse(toScene(r.centre), r.radiusM, r.radiusM);
  changed_->setPath(changedCells);
  heatmap_item_->setPixmap(QPixmap::fromImage(heatmap_->image()));
  const QRectF r = heatmap_->siteRect();
  const QImage& img = heatmap_->image();
  if (img.isNull() || r.isEmpty()) {
    heatmap_item_->setVisible(false);
    return;
  }
  heatmap_item_->setVisible(true);
  heatmap_item_->setTransform(QTransform::fromScale(r.width() / img.width(), r.height() / img.height()));
  heatmap_item_->setPos(flipped(r).topLeft());
  // Cells keep hard edges; an interpolated field is smoothed when magnified.
  heatmap_item_->setTransformationMode(heatmap_->mode() == models::HeatmapModel::Mode::Cells
                                           ? Qt::FastTransformation
                                           : Qt::SmoothTransformation);
  heatmap_item_->setOpacity(map_opacity_ >= 0.0 ? map_opacity_ : (plan_->hasPlanImage() ? 0.75 : 1.0));
}

void FloorPlanView::setPlanOpacity(double opacity) {
  plan_opacity_ = std::clamp(opacity, 0.0, 1.0);
  if (plan_image_) plan_image_->setOpacity(plan_opacity_);
}

void FloorPlanView::setMapOpacity(double opacity) {
  map_opacity_ = std::clamp(opacity, 0.0, 1.0);
  heatmap_item_->setOpacity(map_opacity_);
}

void FloorPlanView::setPointsVisible(bool on) {
  points_visible_ = on;
  if (points_ && heatmap_) points_->setVisible(on);
}

void FloorPlanView::setUnsurveyedSlashesVisible(bool on) {
  if (on == slashes_visible_) return;
  slashes_visible_ = on;
  rebuildPlan();
}

void FloorPlanView::setHighlight(const std::optional<QPointF>& site) {
  delete highlight_;
  highlight_ = nullptr;
  if (!site) return;
  const double r = std::max(0.2, plan_->gridCellSize() * 0.35);
  highlight_ = scene()->addEllipse(QRectF(-r, -r, 2 * r, 2 * r), cosmeticPen(QColor(220, 20, 60), 3.0));
  highlight_->setPos(toScene(*site));
  highlight_->setZValue(HighlightLayer);
  ensureVisible(highlight_, 40, 40);
}

double FloorPlanView::pixelsPerMetre() const { return transform().m11(); }

void FloorPlanView::fitSite() {
  auto_fit_ = true;
  const QRectF b = flipped(plan_->bounds());
  if (b.isEmpty()) return;
  fitInView(b.adjusted(-0.6, -0.6, 0.6, 0.6), Qt::KeepAspectRatio);
  // Leave the bottom strip to the scale bar so it does not cover the plan at the fitted zoom.
  const double m = 1.0 / std::max(1e-9, pixelsPerMetre());  // metres per screen pixel at this zoom
  const double reserve = (fontMetrics().height() + 30 + fit_margins_.bottom()) * m;
  fitInView(b.adjusted(-0.6 - fit_margins_.left() * m, -0.6 - fit_margins_.top() * m,
                       0.6 + fit_margins_.right() * m, 0.6 + reserve),
            Qt::KeepAspectRatio);
}

void FloorPlanView::wheelEvent(QWheelEvent* event) {
  const double factor = std::pow(1.0015, event->angleDelta().y());
  const double target = std::clamp(pixelsPerMetre() * factor, kMinPixelsPerMetre, kMaxPixelsPerMetre);
  const double f = target / pixelsPerMetre();
  if (f != 1.0) {
    auto_fit_ = false;
    scale(f, f);
  }
  event->accept();
}

void FloorPlanView::mouseMoveEvent(QMouseEvent* event) {
  QGraphicsView::mouseMoveEvent(event);
  emit hovered(toSite(mapToScene(event->position().toPoint())));
}

void FloorPlanView::mousePressEvent(QMouseEvent* event) {
  press_.reset();
  if (event->button() == Qt::LeftButton) press_ = event->position().toPoint();
  QGraphicsView::mousePressEvent(event);
}

void FloorPlanView::mouseReleaseEvent(QMouseEvent* event) {
  QGraphicsView::mouseReleaseEvent(event);
  const QPoint at = event->position().toPoint();
  if (event->button() == Qt::LeftButton && press_ &&
      (at - *press_).manhattanLength() < QApplication::startDragDistance())
    emit clicked(toSite(mapToScene(at)));
  press_.reset();
}

void FloorPlanView::mouseDoubleClickEvent(QMouseEvent* event) {
  fitSite();
  event->accept();
}

void FloorPlanView::resizeEvent(QResizeEvent* event) {
  QGraphicsView::resizeEvent(event);
  if (auto_fit_) fitSite();
}

void FloorPlanView::drawForeground(QPainter* painter, const QRectF&) {
  const double ppm = pixelsPerMetre();
  if (!(ppm > 0)) return;
  const double metres = niceLength(110.0 / ppm);
  const int len = static_cast<int>(std::lround(metres * ppm));
  painter->save();
  painter->resetTransform();
  painter->setRenderHint(QPainter::Antialiasing, false);
  const QFontMetrics fm(font());
  const QString text = metres >= 1.0 ? tr("%1 m").arg(metres) : tr("%1 cm").arg(metres * 100.0);
  const int x = 14, y = viewport()->height() - 14;
  const QRect plate(x - 6, y - fm.height() - 12, std::max(len, fm.horizontalAdvance(text)) + 12, fm.height() + 18);
  painter->setPen(QColor(160, 160, 160));
  painter->setBrush(QColor(255, 255, 255, 230));
  painter->drawRect(plate);
  painter->setPen(QPen(QColor(20, 20, 20), 2));
  painter->drawLine(x, y, x + len, y);
  painter->drawLine(x, y - 5, x, y);
  painter->drawLine(x + len, y - 5, x + len, y);
  painter->drawText(QRect(x, y - fm.height() - 8, len, fm.height()), Qt::AlignHCenter | Qt::AlignBottom, text);
  painter->restore();
}

}  // namespace lodestone::app
