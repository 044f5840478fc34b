// HeatmapModel: core raster (cell_raster / idw_raster / gp_raster) -> core colorize -> QImage,
// recomputed when the site or a display setting changes.
#include "heatmap_model.h"

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>

#include "component_names.h"
#include "field/colormap.h"
#include "survey/site_overlap.h"
#include "field/difference_map.h"
#include "gp_map_store.h"
#include "gpmap/change_detection.h"
#include "gpmap/gp_raster.h"
#include "project_model.h"
#include "survey/project.h"

namespace lodestone::models {

HeatmapModel::HeatmapModel(ProjectModel* project, QObject* parent) : QObject(parent), project_(project) {
  params_.metres_per_pixel = 0.05;  // 20 pixels per 1 m cell: crisp cell edges, smooth room masks
  connect(project_, &ProjectModel::siteChanged, this, &HeatmapModel::rebuild);
  rebuild();
}

void HeatmapModel::setComponent(lodestone::Component c) {
  if (c == component_) return;
  component_ = c;
  rebuild();
}

void HeatmapModel::setMode(Mode m) {
  if (m == mode_) return;
  mode_ = m;
  rebuild();
}

void HeatmapModel::setAutoRange(bool on) {
  if (on == autoRange_) return;
  autoRange_ = on;
  rebuild();
}

void HeatmapModel::setFixedRange(double lo, double hi) {
  if (!(lo < hi) || !std::isfinite(lo) || !std::isfinite(hi)) return;
  if (!autoRange_ && lo == fixedLo_ && hi == fixedHi_) return;
  fixedLo_ = lo;
  fixedHi_ = hi;
  autoRange_ = false;
  rebuild();
}

void HeatmapModel::setShowUncertainty(bool on) {
  if (on == showSd_) return;
  showSd_ = on;
  rebuild();
}

void HeatmapModel::setReversed(bool on) {
  if (on == reversed_) return;
  reversed_ = on;
  rebuild();
}

void HeatmapModel::setResolution(double metresPerPixel) {
  if (!(metresPerPixel > 0.0) || metresPerPixel == params_.metres_per_pixel) return;
  params_.metres_per_pixel = metresPerPixel;
  rebuild();
}

void HeatmapModel::setCompareSite(int siteIndex) {
  if (siteIndex >= 0 && !comparableSites().contains(siteIndex)) siteIndex = -1;
  if (siteIndex == compare_) return;
  compare_ = siteIndex;
  rebuild();
}

QList<int> HeatmapModel::comparableSites() const {
  QList<int> out;
  const lodestone::SiteData* here = project_->currentSite();
  if (!here) return out;
  const auto& sites = project_->project().sites;
  for (std::size_t i = 0; i < sites.size(); ++i) {
    if (static_cast<int>(i) == project_->currentSiteIndex()) continue;
    if (lodestone::site_overlap(*here, sites[i]) >= lodestone::kSameFloorOverlap) out << static_cast<int>(i);
  }
  return out;
}

void HeatmapModel::setChangeThreshold(double ut) {
  if (!(ut >= 0.0) || !std::isfinite(ut) || ut == threshold_) return;
  threshold_ = ut;
  rebuild();
}

QString HeatmapModel::title() const {
  if (isDifference_) return tr("\u0394%1 [%2]").arg(componentLabel(component_), fieldUnit());
  if (isUncertainty()) return tr("sd of %1 [%2]").arg(componentLabel(component_), fieldUnit());
  return tr("%1 [%2]").arg(componentLabel(component_), fieldUnit());
}

bool HeatmapModel::componentAvailable(lodestone::Component c) const {
  const auto* sd = project_->currentSite();
  if (!sd) return false;
  for (const auto& fp : sd->fingerprints)
    if (std::isfinite(value(fp.mean, c))) return true;
  return false;
}

double HeatmapModel::valueAt(const QPointF& site) const {
  const lodestone::Raster& r = raster_;
  if (r.width <= 0 || r.height <= 0) return std::numeric_limits<double>::quiet_NaN();
  const int col = static_cast<int>(std::floor((site.x() - r.origin_x) / r.metres_per_pixel));
  const int row = r.height - 1 - static_cast<int>(std::floor((site.y() - r.origin_y) / r.metres_per_pixel));
  if (col < 0 || col >= r.width || row < 0 || row >= r.height) return std::numeric_limits<double>::quiet_NaN();
  return r.at(col, row);
}

QColor HeatmapModel::rampColor(double t) const {
  const lodestone::Rgba c = lodestone::viridis(t, reversed_);
  return QColor(c.r, c.g, c.b, c.a);
}

QColor HeatmapModel::colorForValue(double v) const {
  if (!std::isfinite(v)) return QColor(Qt::transparent);
  const double span = hi_ > lo_ ? hi_ - lo_ : 1.0;  // as core colorize()
  return rampColor((v - lo_) / span);
}

void HeatmapModel::rebuild() {
  raster_ = lodestone::Raster{};
  image_ = QImage();
  siteRect_ = QRectF();
  hasData_ = false;
  isDifference_ = false;
  changed_.clear();
  regions_.clear();
  compared_ = 0;
  error_.clear();
  const auto* sd = project_->currentSite();
  if (!sd) {
    error_ = tr("No site is open.");
    emit changed();
    return;
  }
  if (compare_ >= 0 && compare_ != project_->currentSiteIndex() && project_->site(compare_)) {
    if (mode_ == Mode::GaussianProcess ? buildGpDifference() : buildDifference()) finishImage();
    emit changed();
    return;
  }
  try {
    if (mode_ == Mode::GaussianProcess) {
      QString why;
      const auto m = project_->gpMaps()->map(project_->currentSiteIndex(), component_, &why);
      if (!m) {
        error_ = tr("No Gaussian-process map: %1").arg(why);
        emit changed();
        return;
      }
      raster_ = lodestone::gp_raster(m->map, sd->fingerprints, sd->site,
                                     showSd_ ? lodestone::GpRasterValue::Sd : lodestone::GpRasterValue::Mean, params_);
    } else {
      raster_ = mode_ == Mode::Cells ? lodestone::cell_raster(sd->fingerprints, sd->site, component_, params_)
                                     : lodestone::idw_raster(sd->fingerprints, sd->site, component_, params_);
    }
  } catch (const std::exception& e) {
    error_ = QString::fromStdString(e.what());
    emit changed();
    return;
  }
  const double rmin = raster_.min_value(), rmax = raster_.max_value();
  hasData_ = std::isfinite(rmin);
  if (!hasData_) error_ = tr("No fingerprint of this site has %1.").arg(componentLabel(component_));
  if (autoRange_ || isUncertainty()) {  // the field's fixed range means nothing for an sd
    lo_ = hasData_ && !isUncertainty() ? rmin : 0.0;  // an sd legend starts at "known exactly"
    hi_ = hasData_ ? rmax : 1.0;
    if (!(hi_ > lo_)) hi_ = lo_ + 1.0;  // a flat field still gets a readable legend
  } else {
    lo_ = fixedLo_;
    hi_ = fixedHi_;
  }
  finishImage();
  emit changed();
}

void HeatmapModel::finishImage() {
  const std::vector<std::uint8_t> rgba = lodestone::colorize(raster_, lo_, hi_, reversed_);
  image_ = QImage(rgba.data(), raster_.width, raster_.height, raster_.width * 4, QImage::Format_RGBA8888).copy();
  const double w = raster_.width * raster_.metres_per_pixel, h = raster_.height * raster_.metres_per_pixel;
  siteRect_ = QRectF(raster_.origin_x, raster_.origin_y, w, h);
}

bool HeatmapModel::buildDifference() {
  const auto* sd = project_->currentSite();
  const auto* before = project_->site(compare_);
  isDifference_ = true;
  try {
    const lodestone::DifferenceMap d =
        lodestone::difference_map(before->fingerprints, sd->fingerprints, sd->site, component_, threshold_);
    compared_ = static_cast<int>(d.cells.size());
    if (d.cells.empty()) {
      error_ = tr("No grid cell was measured in both surveys.");
      return false;
    }
    raster_ = lodestone::difference_raster(d, sd->site, params_);
    const double half = sd->site.grid_cell_m / 2.0;
    for (const auto& c : d.cells)
      if (c.changed) changed_ << QRectF(c.centre.x - half, c.centre.y - half, 2 * half, 2 * half);
    // Symmetric, so no change is the middle of the ramp; at least +-threshold so sensor noise stays
    // near the middle colour.
    const double m = std::max({d.max_abs_delta, threshold_, 0.1});
    lo_ = -m;
    hi_ = m;
    hasData_ = true;
    return true;
  } catch (const std::exception& e) {
    error_ = QString::fromStdString(e.what());
    return false;
  }
}

bool HeatmapModel::buildGpDifference() {
  const int now = project_->currentSiteIndex();
  const auto* sd = project_->currentSite();
  isDifference_ = true;
  QString why;
  const auto after = project_->gpMaps()->map(now, component_, &why);
  const auto before = after ? project_->gpMaps()->map(compare_, component_, &why) : nullptr;
  if (!after || !before) {
    error_ = tr("No Gaussian-process map: %1").arg(why);
    return false;
  }
  try {
    // Both maps on this survey's pixel grid and walkable area, so the pixels line up.
    using lodestone::GpRasterValue;
    raster_ = lodestone::gp_raster(after->map, sd->fingerprints, sd->site, GpRasterValue::Mean, params_);
    const lodestone::Raster old =
        lodestone::gp_raster(before->map, sd->fingerprints, sd->site, GpRasterValue::Mean, params_);
    double m = 0.0;
    for (size_t i = 0; i < raster_.values.size(); ++i) {
      raster_.values[i] -= old.values[i];  // NaN stays NaN outside the area
      if (std::isfinite(raster_.values[i])) m = std::max(m, std::abs(static_cast<double>(raster_.values[i])));
    }
    const auto readings = lodestone::change_readings_from_fingerprints(sd->fingerprints, component_);
    compared_ = static_cast<int>(readings.size());
    lodestone::ChangeOptions opt;
    opt.threshold_z = kChangeZ;
    opt.min_readings = lodestone::kMinRegionReadingsFingerprints;
    const lodestone::ChangeResult r = lodestone::detect_changes(before->map, readings, opt);
    for (const auto& g : r.regions)
      regions_ << ChangeRegion{QPointF(g.centre.x, g.centre.y), g.radius_m, g.max_abs_z, g.mean_delta_ut, g.n};
    // Symmetric about no change, at least +-threshold_ so the maps' interpolation noise stays pale.
    m = std::max({m, threshold_, 0.1});
    lo_ = -m;
    hi_ = m;
    hasData_ = true;
    return true;
  } catch (const std::exception& e) {
    error_ = QString::fromStdString(e.what());
    return false;
  }
}

}  // namespace lodestone::models
