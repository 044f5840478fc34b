// HeatmapModel: one field component of the current site rendered as an image: the paper's cell map
// (Figure 7), an inverse-distance interpolation, or the Gaussian-process map's mean or sd (how well
// the map knows the field there), coloured with viridis over an automatic or fixed range. The image is placed in site metres (siteRect()); views only scale and draw it.
#pragma once

#include <QColor>
#include <QImage>
#include <QList>
#include <QObject>
#include <QRectF>
#include <QString>

#include "field/field_components.h"
#include "field/field_raster.h"

namespace lodestone::models {

class ProjectModel;

class HeatmapModel : public QObject {
  Q_OBJECT
  Q_PROPERTY(Mode mode READ mode WRITE setMode NOTIFY changed)
  Q_PROPERTY(bool autoRange READ autoRange WRITE setAutoRange NOTIFY changed)
  Q_PROPERTY(bool reversed READ reversed WRITE setReversed NOTIFY changed)
  Q_PROPERTY(double resolution READ resolution WRITE setResolution NOTIFY changed)
  Q_PROPERTY(bool showUncertainty READ showUncertainty WRITE setShowUncertainty NOTIFY changed)

 public:
  enum class Mode { Cells, Interpolated, GaussianProcess };
  Q_ENUM(Mode)

  explicit HeatmapModel(ProjectModel* project, QObject* parent = nullptr);

  lodestone::Component component() const { return component_; }
  void setComponent(lodestone::Component c);
  Mode mode() const { return mode_; }
  void setMode(Mode m);
  // Auto: the range of the rendered values. Fixed: the same scale for several sites or surveys
  // (the paper's Figures 8-10 reuse Figure 7's scale).
  bool autoRange() const { return autoRange_; }
  void setAutoRange(bool on);
  void setFixedRange(double lo, double hi);  // ignored unless lo < hi; switches auto off
  double fixedMin() const { return fixedLo_; }
  double fixedMax() const { return fixedHi_; }
  // With the Gaussian-process mode: the map's predictive sd of the field (uT) instead of its mean.
  bool showUncertainty() const { return showSd_; }
  void setShowUncertainty(bool on);
  bool isUncertainty() const { return showSd_ && mode_ == Mode::GaussianProcess && !isDifference_; }
  bool reversed() const { return reversed_; }
  void setReversed(bool on);
  double resolution() const { return params_.metres_per_pixel; }  // metres per image pixel
  void setResolution(double metresPerPixel);                      // ignored unless > 0

  // Difference map (the paper's Figures 9-10): this site minus another survey of the same place,
  // per grid cell, on a symmetric range; cells changed by more than the threshold are listed.
  // -1 (or the current site itself) shows the field instead. In the Gaussian-process mode the
  // difference is of the two GP maps, and the change regions are this survey's fingerprints that
  // the other survey's map does not explain (|z| > kChangeZ, core gpmap/change_detection.h).
  // Only a survey of the same floor (core survey/site_overlap.h: footprints overlapping by at
  // least half) can be compared; another site is refused (the field map is shown).
  int compareSite() const { return compare_; }
  void setCompareSite(int siteIndex);
  QList<int> comparableSites() const;  // the other sites of the project that survey this floor
  double changeThreshold() const { return threshold_; }  // uT
  void setChangeThreshold(double ut);                   // ignored unless >= 0
  bool isDifference() const { return isDifference_; }
  const QList<QRectF>& changedCells() const { return changed_; }  // site metres, top() = min y
  struct ChangeRegion {
    QPointF centre;        // site metres
    double radiusM = 0.0;
    double maxAbsZ = 0.0;
    double meanDeltaUt = 0.0;
    int count = 0;         // flagged fingerprints
  };
  static constexpr double kChangeZ = 3.0;   // as lodestone-cli changes' default threshold
  const QList<ChangeRegion>& changeRegions() const { return regions_; }  // largest |z| first
  int comparedCellCount() const { return compared_; }

  // Outputs, valid after changed().
  const QImage& image() const { return image_; }  // RGBA8888, row 0 at the top (largest y)
  QRectF siteRect() const { return siteRect_; }   // image extent in site metres, top() = min y
  double rangeMin() const { return lo_; }         // the values mapped to the ends of the ramp
  double rangeMax() const { return hi_; }
  bool hasData() const { return hasData_; }
  QString errorString() const { return error_; }  // why there is no image, if there is none
  QString title() const;                          // "F [uT]" for a legend
  const lodestone::Raster& raster() const { return raster_; }
  // The value under a site position (NaN outside the raster or where it has no data).
  double valueAt(const QPointF& site) const;

  // The same mapping as the image: value -> colour, and t in [0, 1] -> colour along the ramp.
  QColor colorForValue(double v) const;
  QColor rampColor(double t) const;
  // True when any fingerprint of the current site has a finite value of c (Z and H need gravity).
  bool componentAvailable(lodestone::Component c) const;

 signals:
  void changed();

 private:
  void rebuild();
  bool buildDifference();
  bool buildGpDifference();
  void finishImage();

  ProjectModel* project_;
  lodestone::Component component_ = lodestone::Component::F;
  Mode mode_ = Mode::Cells;
  bool autoRange_ = true;
  double fixedLo_ = 30.0, fixedHi_ = 70.0;  // uT, about the Earth's range
  bool reversed_ = false;
  bool showSd_ = false;
  lodestone::RasterParams params_;
  lodestone::Raster raster_;
  QImage image_;
  QRectF siteRect_;
  double lo_ = 0.0, hi_ = 1.0;
  int compare_ = -1;
  double threshold_ = 2.0;  // uT: four times the sensor noise of Table III
  bool isDifference_ = false;
  QList<QRectF> changed_;
  QList<ChangeRegion> regions_;
  int compared_ = 0;
  bool hasData_ = false;
  QString error_;
};

}  // namespace lodestone::models
