// PosteriorLayer: scene items in site metres (y flipped by FloorPlanView::toScene); markers keep a
// fixed size on screen so the estimate stays visible at any zoom.
#include "posterior_layer.h"

#include <cmath>
#include <numbers>

#include <QGraphicsEllipseItem>
#include <QGraphicsLineItem>
#include <QGraphicsPathItem>
#include <QGraphicsPixmapItem>
#include <QGraphicsScene>
#include <QPainter>
#include <QPainterPath>
#include <QPolygonF>

#include "floor_plan_view.h"
#include "live_localization_model.h"

namespace lodestone::app {

namespace {

const QColor kEstimate(214, 39, 40);      // red: absent from viridis, so it reads over any cell
const QColor kTruth(255, 255, 255);
const QColor kOutline(20, 20, 20);

QPen cosmetic(const QColor& c, double width, Qt::PenStyle style = Qt::SolidLine) {
  QPen pen(c, width, style);
  pen.setCosmetic(true);
  pen.setCapStyle(Qt::RoundCap);
  pen.setJoinStyle(Qt::RoundJoin);
  return pen;
}

void paintEstimate(QPainter* p, const QPointF& c, double r) {
  p->setPen(QPen(Qt::white, 2.0));
  p->setBrush(kEstimate);
  p->drawEllipse(c, r, r);
}

void paintTruth(QPainter* p, const QPointF& c, double r) {
  // A white cross on a dark outline: distinct from the round estimate in shape, not only colour.
  QPainterPath cross;
  cross.moveTo(c + QPointF(-r, 0));
  cross.lineTo(c + QPointF(r, 0));
  cross.moveTo(c + QPointF(0, -r));
  cross.lineTo(c + QPointF(0, r));
  p->setPen(QPen(kOutline, 5.0, Qt::SolidLine, Qt::RoundCap));
  p->drawPath(cross);
  p->setPen(QPen(kTruth, 2.5, Qt::SolidLine, Qt::RoundCap));
  p->drawPath(cross);
}

// A marker drawn in screen pixels at a scene position.
class Marker : public QGraphicsItem {
 public:
  explicit Marker(bool truth) : truth_(truth) { setFlag(ItemIgnoresTransformations); }
  QRectF boundingRect() const override { return {-10, -10, 20, 20}; }
  void paint(QPainter* p, const QStyleOptionGraphicsItem*, QWidget*) override {
    p->setRenderHint(QPainter::Antialiasing);
    if (truth_)
      paintTruth(p, {0, 0}, 7.5);
    else
      paintEstimate(p, {0, 0}, 6.0);
  }

 private:
  bool truth_;
};

// The recent estimates as dots fading with age: independent per-sample estimates are a scatter,
// not a track, and a bold line through them would suggest a path the device never took.
class TrailDots : public QGraphicsItem {
 public:
  static constexpr double kRadiusM = 0.09;
  void setPoints(QList<QPointF> scene) {
    prepareGeometryChange();
    points_ = std::move(scene);
    bounds_ = QPolygonF(points_).boundingRect().adjusted(-kRadiusM, -kRadiusM, kRadiusM, kRadiusM);
  }
  QRectF boundingRect() const override { return bounds_; }
  void paint(QPainter* p, const QStyleOptionGraphicsItem*, QWidget*) override {
    p->setRenderHint(QPainter::Antialiasing);
    p->setPen(Qt::NoPen);
    const double n = static_cast<double>(points_.size());
    for (qsizetype i = 0; i < points_.size(); ++i) {
      QColor c = kEstimate;
      c.setAlpha(static_cast<int>(30 + 200 * (static_cast<double>(i) + 1) / n));
      p->setBrush(c);
      p->drawEllipse(points_[i], kRadiusM, kRadiusM);
    }
  }

 private:
  QList<QPointF> points_;
  QRectF bounds_;
};

QPainterPath polyline(const QList<QPointF>& site) {
  QPainterPath path;
  for (qsizetype i = 0; i < site.size(); ++i) {
    const QPointF p = FloorPlanView::toScene(site[i]);
    if (i == 0) path.moveTo(p); else path.lineTo(p);
  }
  return path;
}

}  // namespace

PosteriorLayer::PosteriorLayer(models::LiveLocalizationModel* model, FloorPlanView* view, QObject* parent)
    : QObject(parent), model_(model), view_(view) {
  QGraphicsScene* scene = view_->scene();
  // Between the plan image and the walls: the rooms' outlines and names stay readable over it.
  posterior_ = scene->addPixmap(QPixmap());
  posterior_->setZValue(static_cast<double>(FloorPlanView::HeatmapLayer) + 0.5);
  posterior_->setTransformationMode(Qt::FastTransformation);  // cells keep hard edges
  posterior_->setOpacity(0.85);
  const double top = FloorPlanView::OverlayLayer;
  kBestHalo_ = scene->addPath(QPainterPath(), cosmetic(kOutline, 4.0));
  kBest_ = scene->addPath(QPainterPath(), cosmetic(Qt::white, 2.0));
  truthTrail_ = scene->addPath(QPainterPath(), cosmetic(kOutline, 1.5, Qt::DashLine));
  trail_ = scene->addPath(QPainterPath(), cosmetic(QColor(214, 39, 40, 70), 1.0));
  dots_ = new TrailDots;
  scene->addItem(dots_);
  // Outline only: a filled ellipse of several metres would wash out the posterior it summarises.
  ellipse_ = scene->addEllipse(QRectF(), cosmetic(kEstimate, 1.8), Qt::NoBrush);
  errorLine_ = scene->addLine(QLineF(), cosmetic(kOutline, 1.2, Qt::DotLine));
  truth_ = new Marker(true);
  estimate_ = new Marker(false);
  scene->addItem(truth_);
  scene->addItem(estimate_);
  QGraphicsItem* order[] = {kBestHalo_, kBest_, truthTrail_, trail_, dots_, ellipse_, errorLine_, truth_, estimate_};
  for (size_t i = 0; i < std::size(order); ++i) order[i]->setZValue(top + static_cast<double>(i) * 0.1);
  connect(model_, &models::LiveLocalizationModel::updated, this, &PosteriorLayer::refresh);
  refresh();
}

PosteriorLayer::~PosteriorLayer() {
  // The view may already be gone with its scene at shutdown; otherwise take the items with us.
  if (!view_ || !view_->scene()) return;
  for (QGraphicsItem* item : std::initializer_list<QGraphicsItem*>{posterior_, kBestHalo_, kBest_, truthTrail_, trail_,
                                                                    dots_, ellipse_, errorLine_, truth_, estimate_})
    delete item;
}

void PosteriorLayer::refresh() {
  const models::LiveSnapshot& s = model_->snapshot();
  const QImage& img = model_->posteriorImage();
  const QRectF r = model_->posteriorRect();
  const bool show = s.valid && !img.isNull() && !r.isEmpty();
  posterior_->setVisible(show);
  if (show) {
    posterior_->setPixmap(QPixmap::fromImage(img));
    posterior_->setTransform(QTransform::fromScale(r.width() / img.width(), r.height() / img.height()));
    posterior_->setPos(r.left(), -r.bottom());
  }
  QPainterPath cells;
  const double half = model_->cellSize() / 2.0;
  for (const QPointF& p : s.kBestPositions) {
    const QPointF c = FloorPlanView::toScene(p);
    cells.addRect(QRectF(c.x() - half, c.y() - half, 2 * half, 2 * half));
  }
  kBest_->setPath(cells);
  kBestHalo_->setPath(cells);
  const QList<QPointF> trail = model_->trail();
  trail_->setPath(polyline(trail));
  QList<QPointF> dots;
  dots.reserve(trail.size());
  for (const QPointF& p : trail) dots << FloorPlanView::toScene(p);
  static_cast<TrailDots*>(dots_)->setPoints(std::move(dots));
  truthTrail_->setPath(polyline(model_->truthTrail()));

  estimate_->setVisible(s.valid);
  ellipse_->setVisible(s.valid);
  const bool truth = s.valid && s.truth.has_value();
  truth_->setVisible(truth);
  errorLine_->setVisible(truth);
  if (!s.valid) return;
  const QPointF at = FloorPlanView::toScene(s.position);
  estimate_->setPos(at);
  ellipse_->setRect(QRectF(-s.ellipse.semiMajor, -s.ellipse.semiMinor, 2 * s.ellipse.semiMajor, 2 * s.ellipse.semiMinor));
  ellipse_->setPos(at);
  ellipse_->setRotation(-s.ellipse.angleRad * 180.0 / std::numbers::pi);  // the flip turns ccw into cw
  if (truth) {
    const QPointF t = FloorPlanView::toScene(*s.truth);
    truth_->setPos(t);
    errorLine_->setLine(QLineF(t, at));
  }
}

QPixmap PosteriorLayer::symbol(Symbol s, int size) {
  QPixmap pm(size, size);
  pm.fill(Qt::transparent);
  QPainter p(&pm);
  p.setRenderHint(QPainter::Antialiasing);
  const QPointF c(size / 2.0, size / 2.0);
  const double r = size * 0.36;
  switch (s) {
    case Symbol::Estimate: paintEstimate(&p, c, size * 0.28); break;
    case Symbol::Truth: paintTruth(&p, c, r); break;
    case Symbol::Trail:
      p.setPen(Qt::NoPen);
      for (int i = 0; i < 4; ++i) {
        QColor dot = kEstimate;
        dot.setAlpha(60 + 50 * i);
        p.setBrush(dot);
        p.drawEllipse(QPointF(3 + i * (size - 6) / 3.0, size - 3 - i * (size - 6) / 3.0), 2.0, 2.0);
      }
      break;
    case Symbol::TruthTrail:
      p.setPen(QPen(kOutline, 1.5, Qt::DashLine));
      p.drawLine(QPointF(2, size - 3), QPointF(size - 2, 3));
      break;
    case Symbol::Ellipse:
      p.setPen(QPen(kEstimate, 1.8));
      p.drawEllipse(c, r * 1.25, r * 0.7);
      break;
    case Symbol::KBest:
      p.setPen(QPen(kOutline, 4.0));
      p.drawRect(QRectF(c.x() - r, c.y() - r, 2 * r, 2 * r));
      p.setPen(QPen(Qt::white, 2.0));
      p.drawRect(QRectF(c.x() - r, c.y() - r, 2 * r, 2 * r));
      break;
  }
  return pm;
}

}  // namespace lodestone::app
