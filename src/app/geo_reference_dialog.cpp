// The geo-reference form: three spin boxes in degrees, OK / Cancel, and Remove for a site that has one.
#include "geo_reference_dialog.h"

#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QLabel>
#include <QPushButton>
#include <QVBoxLayout>

namespace lodestone::app {

namespace {
QDoubleSpinBox* degrees(double lo, double hi, int decimals, QWidget* parent) {
  auto* box = new QDoubleSpinBox(parent);
  box->setRange(lo, hi);
  box->setDecimals(decimals);
  box->setSuffix(QStringLiteral("\u00b0"));
  box->setAccelerated(true);
  return box;
}
}  // namespace

GeoReferenceDialog::GeoReferenceDialog(const QString& siteName, const std::optional<lodestone::GeoReference>& current,
                                       QWidget* parent)
    : QDialog(parent) {
  setWindowTitle(tr("Geo-reference %1").arg(siteName));
  auto* layout = new QVBoxLayout(this);
  auto* intro = new QLabel(tr("Place the site on the globe so GeoJSON and GeoPackage exports are in longitude and "
                              "latitude (WGS 84). Give the latitude and longitude of the site origin (x = 0, y = 0) "
                              "and the bearing of the site's +y axis, in degrees clockwise from north."),
                           this);
  intro->setWordWrap(true);
  layout->addWidget(intro);
  auto* form = new QFormLayout;
  // Seven decimals of a degree are about a centimetre.
  lat_ = degrees(-89.0, 89.0, 7, this);
  lat_->setObjectName(QStringLiteral("geoLatitude"));
  lon_ = degrees(-180.0, 180.0, 7, this);
  lon_->setObjectName(QStringLiteral("geoLongitude"));
  bearing_ = degrees(0.0, 359.99, 2, this);
  bearing_->setObjectName(QStringLiteral("geoBearing"));
  bearing_->setWrapping(true);
  form->addRow(tr("Origin latitude:"), lat_);
  form->addRow(tr("Origin longitude:"), lon_);
  form->addRow(tr("Bearing of +y:"), bearing_);
  layout->addLayout(form);
  if (current) setValues(current->origin_lat_deg, current->origin_lon_deg, current->rotation_deg);

  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
  if (current) {
    QPushButton* remove = buttons->addButton(tr("Remove geo-reference"), QDialogButtonBox::DestructiveRole);
    remove->setObjectName(QStringLiteral("geoRemove"));
    connect(remove, &QPushButton::clicked, this, [this] {
      removed_ = true;
      accept();
    });
  }
  connect(buttons, &QDialogButtonBox::accepted, this, [this] {
    removed_ = false;
    accept();
  });
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  layout->addWidget(buttons);
}

void GeoReferenceDialog::setValues(double latDeg, double lonDeg, double bearingDeg) {
  lat_->setValue(latDeg);
  lon_->setValue(lonDeg);
  bearing_->setValue(bearingDeg);
}

std::optional<lodestone::GeoReference> GeoReferenceDialog::geoReference() const {
  if (removed_) return std::nullopt;
  return lodestone::GeoReference{lat_->value(), lon_->value(), bearing_->value()};
}

}  // namespace lodestone::app
