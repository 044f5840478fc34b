// FloorPlanModel: the current site's geometry in Qt types for drawing: the floor-plan image and its
// placement, rooms, obstacles, fingerprint positions and the unsurveyed grid cells (Figure 7 slashes).
// All coordinates are site metres with y UP; a QRectF's top() is its minimum y. Views flip.
#pragma once

#include <QImage>
#include <QList>
#include <QObject>
#include <QPolygonF>
#include <QRectF>
#include <QString>
#include <QTransform>

namespace lodestone::models {

class ProjectModel;

struct RoomShape {
  QString name;
  QPolygonF outline;
  QPointF labelPosition;  // centre of the outline's bounding box
};

class FloorPlanModel : public QObject {
  Q_OBJECT

 public:
  explicit FloorPlanModel(ProjectModel* project, QObject* parent = nullptr);

  QString siteName() const { return siteName_; }
  // The embedded plan image, or a null image when the site has none or it cannot be decoded. An
  // unscaled plan is placed at kProvisionalMetresPerPixel so it can be seen and calibrated.
  const QImage& planImage() const { return planImage_; }
  bool hasPlanImage() const { return !planImage_.isNull(); }
  QTransform pixelToSite() const { return pixelToSite_; }   // image pixel (u, v) -> site metres
  QPointF siteToPixel(const QPointF& site) const { return pixelToSite_.inverted().map(site); }
  static constexpr double kProvisionalMetresPerPixel = 0.01;
  bool isScaled() const { return metresPerPixel_ > 0.0; }
  double metresPerPixel() const { return metresPerPixel_; }  // 0 until the surveyor sets the scale
  QPointF originPixel() const { return originPixel_; }
  // The site +x axis, degrees counter-clockwise on screen from the plan image's rightward
  // direction (core FloorPlan::rotation_deg); the view draws the plan turned by minus this.
  double rotationDeg() const { return rotationDeg_; }
  QSize planPixelSize() const { return planPixelSize_; }     // as stored in the site (0 x 0 if none)
  QPointF gridOrigin() const { return gridOrigin_; }
  const QList<RoomShape>& rooms() const { return rooms_; }
  const QList<QPolygonF>& obstacles() const { return obstacles_; }
  const QList<QPointF>& fingerprintPositions() const { return fingerprints_; }
  double gridCellSize() const { return cell_; }
  // Grid cells (squares of the site's grid_cell_m, their corners on grid_origin + k * cell) whose
  // centre lies in a room (or, without rooms, in the fingerprints' bounding box) and which hold no
  // fingerprint or lie in an obstacle: "no measurement could be obtained here".
  const QList<QRectF>& unsurveyedCells() const { return unsurveyed_; }
  // Everything there is to draw: rooms, obstacles, fingerprints and the plan image.
  QRectF bounds() const { return bounds_; }

 signals:
  void changed();

 private:
  void rebuild();

  ProjectModel* project_;
  QString siteName_;
  QImage planImage_;
  QTransform pixelToSite_;
  QList<RoomShape> rooms_;
  QList<QPolygonF> obstacles_;
  QList<QPointF> fingerprints_;
  QList<QRectF> unsurveyed_;
  QRectF bounds_;
  double cell_ = 1.0;
  double metresPerPixel_ = 0.0;
  double rotationDeg_ = 0.0;
  QPointF originPixel_;
  QSize planPixelSize_;
  QPointF gridOrigin_;
};

}  // namespace lodestone::models
