// PlanEditor: what the Floor plan page can do to the current site, each edit validated here and
// pushed as an undoable command (models/plan_commands.h) onto ProjectModel::undoStack(): import a
// plan image (PNG, JPEG, or a PDF page when Qt PDF is built in), set the scale from two plan pixels
// and a typed distance, move the origin, turn the axes, set the grid, add and remove rooms and
// obstacles, geo-reference the site.
// Positions are site metres except the plan-pixel arguments, which are full-resolution image pixels.
#pragma once

#include <QObject>
#include <QPointF>
#include <QPolygonF>
#include <QString>

#include <optional>

#include "survey/plan_scale.h"
#include "survey/site.h"

namespace lodestone::models {

class ProjectModel;

class PlanEditor : public QObject {
  Q_OBJECT

 public:
  explicit PlanEditor(ProjectModel* project, QObject* parent = nullptr);

  static bool pdfSupported();          // this build links Qt PDF
  static QString importFileFilter();   // for a file dialog
  // Embeds the image (the PDF page rendered at `pdfDpi`). A site without rooms, obstacles or
  // fingerprints starts unscaled with the origin at the image's bottom-left corner; a site with
  // content keeps its frame so nothing moves. False with *error set when the file is unusable.
  bool importPlan(const QString& path, QString* error = nullptr, int pdfPage = 0, double pdfDpi = 150.0);

  // The scale check of a reference (throws nothing: invalid references give metres_per_pixel 0).
  lodestone::ScaleCheck checkScale(const QPointF& aPx, const QPointF& bPx, double metres) const;
  // Sets the scale; existing rooms, obstacles and fingerprints keep their plan pixels.
  bool setScale(const QPointF& aPx, const QPointF& bPx, double metres, QString* error = nullptr);
  bool setOrigin(const QPointF& px, QString* error = nullptr);  // the site origin at this plan pixel
  // Turns the site axes so +x runs from the origin through this plan pixel (core
  // axis_rotation_from); everything keeps its plan pixel. Refused on the origin itself.
  bool setAxis(const QPointF& alongXPx, QString* error = nullptr);
  bool setGrid(double cellMetres, const QPointF& originMetres, QString* error = nullptr);
  // Places the site on the globe (GeoJSON and GeoPackage exports in WGS 84): the site origin at
  // (latitude, longitude) and the bearing of its +y axis clockwise from north; nullopt removes it.
  // Refused outside -89..89 / -180..180 degrees. One undo step; nothing on the plan moves.
  bool setGeoReference(const std::optional<lodestone::GeoReference>& geo, QString* error = nullptr);
  bool addRoom(const QString& name, const QPolygonF& outline, QString* error = nullptr);
  bool addObstacle(const QPolygonF& outline, QString* error = nullptr);
  bool removeRoom(int index);
  bool removeObstacle(int index);
  QString nextRoomName() const;  // "Room 3" when there are two

 private:
  bool pushSite(lodestone::Site after, const QString& text, QString* error);
  ProjectModel* project_;
};

}  // namespace lodestone::models
