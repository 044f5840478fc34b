// FloorPlanModel: converts the core Site into polygons, an image and the list of grid cells where
// the survey has no fingerprint, recomputed only when the current site changes (never in paint code).
#include "floor_plan_model.h"

#include <cmath>

#include "project_model.h"
#include "survey/project.h"
#include "survey/unsurveyed_cells.h"

namespace lodestone::models {

namespace {

QPolygonF toPolygon(const lodestone::Polygon& poly) {
  QPolygonF out;
  out.reserve(static_cast<qsizetype>(poly.size()));
  for (const auto& p : poly) out << QPointF(p.x, p.y);
  return out;
}

// Cells of the site grid that should have been measured but were not (or could not be).
QList<QRectF> findUnsurveyedCells(const lodestone::SiteData& sd, const QRectF& area) {
  QList<QRectF> out;
  if (area.isEmpty()) return out;
  lodestone::Bounds b;
  b.extend({area.left(), area.top()});
  b.extend({area.right(), area.bottom()});
  for (const auto& cell : lodestone::unsurveyed_cells(sd, b))
    out << QRectF(cell.corner.x, cell.corner.y, cell.size, cell.size);
  return out;
}

}  // namespace

FloorPlanModel::FloorPlanModel(ProjectModel* project, QObject* parent) : QObject(parent), project_(project) {
  connect(project_, &ProjectModel::siteChanged, this, &FloorPlanModel::rebuild);
  rebuild();
}

void FloorPlanModel::rebuild() {
  siteName_.clear();
  planImage_ = QImage();
  metresPerPixel_ = 0.0;
  rotationDeg_ = 0.0;
  planPixelSize_ = QSize();
  pixelToSite_ = QTransform();
  rooms_.clear();
  obstacles_.clear();
  fingerprints_.clear();
  unsurveyed_.clear();
  bounds_ = QRectF();
  const lodestone::SiteData* sd = project_->currentSite();
  if (!sd) {
    emit changed();
    return;
  }
  const lodestone::Site& site = sd->site;
  siteName_ = QString::fromStdString(site.name);
  cell_ = site.grid_cell_m;

  lodestone::Bounds fb;
  for (const auto& fp : sd->fingerprints) {
    fingerprints_ << QPointF(fp.position.x, fp.position.y);
    fb.extend(fp.position);
  }
  // Each fingerprint stands for the cell around it.
  const QRectF fpBox = fb.valid ? QRectF(fb.min_x - cell_ / 2, fb.min_y - cell_ / 2, fb.width() + cell_,
                                         fb.height() + cell_)
                                : QRectF();
  QRectF roomBox;
  for (const auto& room : site.rooms) {
    RoomShape shape{QString::fromStdString(room.name), toPolygon(room.outline), {}};
    const QRectF b = shape.outline.boundingRect();
    shape.labelPosition = b.center();
    roomBox = roomBox.isNull() ? b : roomBox.united(b);
    rooms_ << shape;
  }
  for (const auto& o : site.obstacles) obstacles_ << toPolygon(o);

  const lodestone::FloorPlan& plan = site.plan;
  metresPerPixel_ = plan.scaled() ? plan.metres_per_pixel : 0.0;
  originPixel_ = QPointF(plan.origin_u_px, plan.origin_v_px);
  planPixelSize_ = QSize(plan.width_px, plan.height_px);
  gridOrigin_ = QPointF(site.grid_origin.x, site.grid_origin.y);
  rotationDeg_ = plan.rotation_deg;
  // The core's pixel -> metre map (scale, origin, axis rotation) is affine: read its transform off
  // three pixels, so the view draws the plan exactly where the core puts every point.
  lodestone::FloorPlan frame = plan;
  if (!frame.scaled()) frame.metres_per_pixel = kProvisionalMetresPerPixel;
  const lodestone::Point2 o = frame.to_site(0, 0), du = frame.to_site(1, 0), dv = frame.to_site(0, 1);
  pixelToSite_ = QTransform(du.x - o.x, du.y - o.y, dv.x - o.x, dv.y - o.y, o.x, o.y);
  if (!plan.image.empty()) planImage_ = QImage::fromData(plan.image.data(), static_cast<int>(plan.image.size()));

  bounds_ = roomBox.united(fpBox);
  if (hasPlanImage()) bounds_ = bounds_.united(pixelToSite_.mapRect(QRectF(planImage_.rect())));
  unsurveyed_ = findUnsurveyedCells(*sd, site.rooms.empty() ? fpBox : roomBox);
  emit changed();
}

}  // namespace lodestone::models
