// "Geo-reference...": where the site is on the globe, for the GeoJSON and GeoPackage exports in
// WGS 84. One plan point (the site origin) with its latitude and longitude, and the bearing of the
// site's +y axis clockwise from north (read it off a map or a compass along a long wall).
#pragma once

#include <QDialog>

#include <optional>

#include "survey/site.h"

class QDoubleSpinBox;

namespace lodestone::app {

class GeoReferenceDialog : public QDialog {
  Q_OBJECT

 public:
  // `current`: the site's geo-reference, shown for editing (and removable) when set.
  GeoReferenceDialog(const QString& siteName, const std::optional<lodestone::GeoReference>& current,
                     QWidget* parent = nullptr);

  // After accept(): the geo-reference typed, or nullopt when the user chose Remove.
  std::optional<lodestone::GeoReference> geoReference() const;
  void setValues(double latDeg, double lonDeg, double bearingDeg);  // for tests and presets

 private:
  QDoubleSpinBox* lat_;
  QDoubleSpinBox* lon_;
  QDoubleSpinBox* bearing_;
  bool removed_ = false;
};

}  // namespace lodestone::app
