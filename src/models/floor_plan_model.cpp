// FloorPlanModel: converts the core Site into polygons, an image and the list of grid cells where
// the survey has no fingerprint, recomputed only when the current site changes (never in paint code).
#include "floor_plan_model.h"

#include <cmath>
#include <set>
#include <utility>

#include "project_model.h"
#include "survey/project.h"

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
  const lodestone::Site& site = sd.site;
  const double c = site.grid_cell_m;
  QList<QRectF> out;
  if (!(c > 0.0) || area.isEmpty()) return out;
  const double gx = site.grid_origin.x, gy = site.grid_origin.y;
  auto cellOf = [&](double x, double y) {
    return std::pair<long, long>{static_cast<long>(std::floor((x - gx) / c)),
                                 static_cast<long>(std::floor((y - gy) / c))};
  };
  std::set<std::pair<long, long>> measured;
  for (const auto& fp : sd.fingerprints) measured.insert(cellOf(fp.position.x, fp.position.y));
  const auto [i0, j0] = cellOf(area.left(), area.top());
  const auto [i1, j1] = cellOf(area.right(), area.bottom());
  for (long j = j0; j <= j1; ++j)
    for (long i = i0; i <= i1; ++i) {
      const lodestone::Point2 centre{gx + (i + 0.5) * c, gy + (j + 0.5) * c};
      const bool inArea = site.rooms.empty() ? area.contains(centre.x, centre.y) : site.room_at(centre) >= 0;
      if (!inArea) continue;
      if (site.in_obstacle(centre) || !measured.count({i, j}))
        out << QRectF(gx + i * c, gy + j * c, c, c);
    }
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
  if (!plan.image.empty() && plan.scaled()) {
    planImage_ = QImage::fromData(plan.image.data(), static_cast<int>(plan.image.size()));
    // x = (u - u0) * m, y = (v0 - v) * m: image rows grow down, site y grows up.
    const double m = plan.metres_per_pixel;
    pixelToSite_ = QTransform(m, 0, 0, -m, -plan.origin_u_px * m, plan.origin_v_px * m);
  }

  bounds_ = roomBox.united(fpBox);
  if (hasPlanImage()) bounds_ = bounds_.united(pixelToSite_.mapRect(QRectF(planImage_.rect())));
  unsurveyed_ = findUnsurveyedCells(*sd, site.rooms.empty() ? fpBox : roomBox);
  emit changed();
}

}  // namespace lodestone::models
