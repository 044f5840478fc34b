// PlanEditor: validation and messages for plan edits; the edits themselves are undo commands.
#include "plan_editor.h"

#include <cmath>
#include <exception>

#include <QBuffer>
#include <QFile>
#include <QFileInfo>
#include <QImage>
#include <QLocale>
#include <QUndoStack>

#if LODESTONE_HAVE_QTPDF
#include <QPdfDocument>
#endif

#include "plan_commands.h"
#include "project_model.h"
#include "survey/geometry.h"

namespace lodestone::models {

namespace {

void setError(QString* error, const QString& text) {
  if (error) *error = text;
}

lodestone::Polygon toCore(const QPolygonF& poly) {
  lodestone::Polygon out;
  for (const QPointF& p : poly) out.push_back({p.x(), p.y()});
  if (out.size() > 1 && out.front() == out.back()) out.pop_back();  // QPolygonF may close itself
  return out;
}

constexpr double kMinAreaM2 = 0.01;

}  // namespace

PlanEditor::PlanEditor(ProjectModel* project, QObject* parent) : QObject(parent), project_(project) {}

bool PlanEditor::pdfSupported() { return LODESTONE_HAVE_QTPDF != 0; }

QString PlanEditor::importFileFilter() {
  return pdfSupported() ? tr("Floor plans (*.png *.jpg *.jpeg *.pdf);;All files (*)")
                        : tr("Floor plans (*.png *.jpg *.jpeg);;All files (*)");
}

bool PlanEditor::pushSite(lodestone::Site after, const QString& text, QString* error) {
  const int index = project_->currentSiteIndex();
  const lodestone::SiteData* sd = project_->currentSite();
  if (!sd) {
    setError(error, tr("No site is open."));
    return false;
  }
  QUndoStack* stack = project_->undoStack();
  const int before = stack->index();
  // push() runs redo(); a command whose commit failed is obsolete and is dropped from the stack.
  stack->push(new SiteEditCommand(project_, index, sd->site, std::move(after), text));
  const bool ok = stack->index() > before;
  if (!ok) setError(error, tr("The change could not be recorded."));
  return ok;
}

bool PlanEditor::importPlan(const QString& path, QString* error, int pdfPage, double pdfDpi) {
  const lodestone::SiteData* sd = project_->currentSite();
  if (!sd) {
    setError(error, tr("No site is open."));
    return false;
  }
  QByteArray bytes;
  QImage image;
  if (QFileInfo(path).suffix().compare(QStringLiteral("pdf"), Qt::CaseInsensitive) == 0) {
#if LODESTONE_HAVE_QTPDF
    QPdfDocument doc;
    if (doc.load(path) != QPdfDocument::Error::None) {
      setError(error, tr("%1: not a readable PDF file.").arg(path));
      return false;
    }
    if (pdfPage < 0 || pdfPage >= doc.pageCount()) {
      setError(error, tr("%1 has %n page(s); page %2 does not exist.", nullptr, doc.pageCount()).arg(path).arg(pdfPage + 1));
      return false;
    }
    const QSizeF points = doc.pagePointSize(pdfPage);
    const QSize size((points * pdfDpi / 72.0).toSize());
    image = doc.render(pdfPage, size);
    if (image.isNull()) {
      setError(error, tr("%1: page %2 could not be rendered.").arg(path).arg(pdfPage + 1));
      return false;
    }
    QBuffer buffer(&bytes);
    buffer.open(QIODevice::WriteOnly);
    image.save(&buffer, "PNG");
#else
    Q_UNUSED(pdfPage);
    Q_UNUSED(pdfDpi);
    setError(error, tr("This build of Lodestone cannot read PDF files (it was built without Qt PDF, "
                       "Debian package qt6-pdf-dev). Export the page as PNG and import that."));
    return false;
#endif
  } else {
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly)) {
      setError(error, tr("%1: cannot be read (%2).").arg(path, file.errorString()));
      return false;
    }
    bytes = file.readAll();
    image = QImage::fromData(bytes);
    if (image.isNull()) {
      setError(error, tr("%1: not a PNG or JPEG image Lodestone can read.").arg(path));
      return false;
    }
  }
  lodestone::Site after = sd->site;
  lodestone::FloorPlan& plan = after.plan;
  plan.image_path = path.toStdString();
  plan.image.assign(bytes.begin(), bytes.end());
  plan.width_px = image.width();
  plan.height_px = image.height();
  const bool empty = sd->fingerprints.empty() && sd->site.rooms.empty() && sd->site.obstacles.empty();
  if (empty) {
    plan.metres_per_pixel = 0.0;  // the surveyor sets it with two clicks and a distance
    plan.origin_u_px = 0.0;
    plan.origin_v_px = image.height();
    plan.rotation_deg = 0.0;  // a new plan starts upright; the Axis tool turns it
  }
  return pushSite(std::move(after), tr("Import floor plan %1").arg(QFileInfo(path).fileName()), error);
}

lodestone::ScaleCheck PlanEditor::checkScale(const QPointF& aPx, const QPointF& bPx, double metres) const {
  const lodestone::SiteData* sd = project_->currentSite();
  try {
    return lodestone::check_scale_reference({{aPx.x(), aPx.y()}, {bPx.x(), bPx.y()}, metres},
                                            sd ? sd->site.plan.width_px : 0);
  } catch (const std::exception&) {
    return {};
  }
}

bool PlanEditor::setScale(const QPointF& aPx, const QPointF& bPx, double metres, QString* error) {
  const lodestone::SiteData* sd = project_->currentSite();
  if (!sd) {
    setError(error, tr("No site is open."));
    return false;
  }
  double mpp = 0.0;
  try {
    mpp = lodestone::metres_per_pixel_from({{aPx.x(), aPx.y()}, {bPx.x(), bPx.y()}, metres});
  } catch (const std::exception& e) {
    setError(error, QString::fromStdString(e.what()));
    return false;
  }
  const lodestone::FloorPlan plan = sd->site.plan;
  const int index = project_->currentSiteIndex();
  QUndoStack* stack = project_->undoStack();
  const int before = stack->index();
  stack->push(new ReframeSiteCommand(project_, index, plan, lodestone::with_scale(plan, mpp),
                                     tr("Set plan scale to %1 m/px").arg(QLocale().toString(mpp, 'g', 4))));
  if (stack->index() == before) {
    setError(error, tr("The new scale could not be recorded."));
    return false;
  }
  return true;
}

bool PlanEditor::setOrigin(const QPointF& px, QString* error) {
  const lodestone::SiteData* sd = project_->currentSite();
  if (!sd) {
    setError(error, tr("No site is open."));
    return false;
  }
  if (!std::isfinite(px.x()) || !std::isfinite(px.y())) {
    setError(error, tr("The origin must be a point on the plan."));
    return false;
  }
  const lodestone::FloorPlan plan = sd->site.plan;
  QUndoStack* stack = project_->undoStack();
  const int before = stack->index();
  stack->push(new ReframeSiteCommand(project_, project_->currentSiteIndex(), plan,
                                     lodestone::with_origin(plan, {px.x(), px.y()}), tr("Move the site origin")));
  if (stack->index() == before) {
    setError(error, tr("The new origin could not be recorded."));
    return false;
  }
  return true;
}

bool PlanEditor::setAxis(const QPointF& alongXPx, QString* error) {
  const lodestone::SiteData* sd = project_->currentSite();
  if (!sd) {
    setError(error, tr("No site is open."));
    return false;
  }
  const lodestone::FloorPlan plan = sd->site.plan;
  double degrees = 0.0;
  try {
    degrees = lodestone::axis_rotation_from(plan, {alongXPx.x(), alongXPx.y()});
  } catch (const std::exception&) {
    setError(error, tr("Click a point away from the origin, in the direction the site's x axis should run."));
    return false;
  }
  if (degrees == plan.rotation_deg) return true;
  QUndoStack* stack = project_->undoStack();
  const int before = stack->index();
  stack->push(new ReframeSiteCommand(project_, project_->currentSiteIndex(), plan, lodestone::with_rotation(plan, degrees),
                                     tr("Turn the site x axis to %1\u00b0").arg(QLocale().toString(degrees, 'f', 1))));
  if (stack->index() == before) {
    setError(error, tr("The new axis direction could not be recorded."));
    return false;
  }
  return true;
}

bool PlanEditor::setGrid(double cellMetres, const QPointF& originMetres, QString* error) {
  const lodestone::SiteData* sd = project_->currentSite();
  if (!sd) {
    setError(error, tr("No site is open."));
    return false;
  }
  if (!std::isfinite(cellMetres) || cellMetres < 0.1 || cellMetres > 10.0) {
    setError(error, tr("The grid cell must be between 0.1 m and 10 m."));
    return false;
  }
  lodestone::Site after = sd->site;
  if (after.grid_cell_m == cellMetres && after.grid_origin == lodestone::Point2{originMetres.x(), originMetres.y()})
    return true;
  after.grid_cell_m = cellMetres;
  after.grid_origin = {originMetres.x(), originMetres.y()};
  return pushSite(std::move(after), tr("Set grid to %1 m").arg(cellMetres), error);
}

bool PlanEditor::setGeoReference(const std::optional<lodestone::GeoReference>& geo, QString* error) {
  const lodestone::SiteData* sd = project_->currentSite();
  if (!sd) {
    setError(error, tr("No site is open."));
    return false;
  }
  lodestone::Site after = sd->site;
  if (geo) {
    // The local projection of the exports divides by cos(latitude): no poles.
    if (!std::isfinite(geo->origin_lat_deg) || std::abs(geo->origin_lat_deg) > 89.0) {
      setError(error, tr("The latitude must be between -89\u00b0 and 89\u00b0."));
      return false;
    }
    if (!std::isfinite(geo->origin_lon_deg) || std::abs(geo->origin_lon_deg) > 180.0) {
      setError(error, tr("The longitude must be between -180\u00b0 and 180\u00b0."));
      return false;
    }
    if (!std::isfinite(geo->rotation_deg)) {
      setError(error, tr("The bearing must be a number of degrees."));
      return false;
    }
    lodestone::GeoReference g = *geo;
    g.rotation_deg = std::fmod(std::fmod(g.rotation_deg, 360.0) + 360.0, 360.0);
    after.geo = g;
  } else {
    after.geo.reset();
  }
  const auto same = [](const std::optional<lodestone::GeoReference>& a, const std::optional<lodestone::GeoReference>& b) {
    if (!a || !b) return !a && !b;
    return a->origin_lat_deg == b->origin_lat_deg && a->origin_lon_deg == b->origin_lon_deg &&
           a->rotation_deg == b->rotation_deg;
  };
  if (same(after.geo, sd->site.geo)) return true;
  return pushSite(std::move(after), after.geo ? tr("Set geo-reference") : tr("Remove geo-reference"), error);
}

QString PlanEditor::nextRoomName() const {
  const lodestone::SiteData* sd = project_->currentSite();
  const int n = sd ? static_cast<int>(sd->site.rooms.size()) : 0;
  for (int k = n + 1;; ++k) {
    const QString name = tr("Room %1").arg(k);
    if (!sd || sd->site.room_index(name.toStdString()) < 0) return name;
  }
}

bool PlanEditor::addRoom(const QString& name, const QPolygonF& outline, QString* error) {
  const lodestone::SiteData* sd = project_->currentSite();
  if (!sd) {
    setError(error, tr("No site is open."));
    return false;
  }
  const QString trimmed = name.trimmed().isEmpty() ? nextRoomName() : name.trimmed();
  if (sd->site.room_index(trimmed.toStdString()) >= 0) {
    setError(error, tr("There is already a room called %1.").arg(trimmed));
    return false;
  }
  lodestone::Polygon poly = toCore(outline);
  if (poly.size() < 3 || lodestone::polygon_area(poly) < kMinAreaM2) {
    setError(error, tr("A room needs at least three corners around a real area."));
    return false;
  }
  lodestone::Site after = sd->site;
  after.rooms.push_back({trimmed.toStdString(), std::move(poly)});
  return pushSite(std::move(after), tr("Add room %1").arg(trimmed), error);
}

bool PlanEditor::addObstacle(const QPolygonF& outline, QString* error) {
  const lodestone::SiteData* sd = project_->currentSite();
  if (!sd) {
    setError(error, tr("No site is open."));
    return false;
  }
  lodestone::Polygon poly = toCore(outline);
  if (poly.size() < 3 || lodestone::polygon_area(poly) < kMinAreaM2) {
    setError(error, tr("An obstacle needs an area (drag two opposite corners)."));
    return false;
  }
  lodestone::Site after = sd->site;
  after.obstacles.push_back(std::move(poly));
  return pushSite(std::move(after), tr("Mark obstacle"), error);
}

bool PlanEditor::removeRoom(int index) {
  const lodestone::SiteData* sd = project_->currentSite();
  if (!sd || index < 0 || index >= static_cast<int>(sd->site.rooms.size())) return false;
  lodestone::Site after = sd->site;
  const QString name = QString::fromStdString(after.rooms[static_cast<size_t>(index)].name);
  after.rooms.erase(after.rooms.begin() + index);
  return pushSite(std::move(after), tr("Remove room %1").arg(name), nullptr);
}

bool PlanEditor::removeObstacle(int index) {
  const lodestone::SiteData* sd = project_->currentSite();
  if (!sd || index < 0 || index >= static_cast<int>(sd->site.obstacles.size())) return false;
  lodestone::Site after = sd->site;
  after.obstacles.erase(after.obstacles.begin() + index);
  return pushSite(std::move(after), tr("Remove obstacle"), nullptr);
}

}  // namespace lodestone::models
