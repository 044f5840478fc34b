// Coverage map and traffic lights: painting only.
#include "calibration_indicators.h"

#include <algorithm>
#include <numbers>

#include <QLocale>
#include <QPainter>

namespace lodestone::app {

namespace {
QColor lightColour(models::MetricLight::Colour c) {
  switch (c) {
    case models::MetricLight::Colour::Green: return {40, 170, 70};
    case models::MetricLight::Colour::Amber: return {235, 170, 30};
    case models::MetricLight::Colour::Red: return {210, 50, 40};
    case models::MetricLight::Colour::None: break;
  }
  return {170, 170, 170};
}
}  // namespace

CalibrationCoverageView::CalibrationCoverageView(QWidget* parent) : QWidget(parent) {
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
}

void CalibrationCoverageView::setCoverage(models::CoverageMap map) {
  map_ = std::move(map);
  update();
}

void CalibrationCoverageView::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.setRenderHint(QPainter::Antialiasing);
  p.fillRect(rect(), palette().base());
  const QFontMetrics fm = p.fontMetrics();
  const bool sphere = map_.kind == lodestone::CoverageKind::Sphere;
  const int n = static_cast<int>(map_.cells.size());
  const QString title = sphere ? tr("Coverage: %1 of %2 sphere regions filled").arg(n - map_.empty()).arg(n)
                               : tr("Coverage: %1 of %2 circle sectors filled").arg(n - map_.empty()).arg(n);
  p.setPen(palette().text().color());
  p.drawText(QRect(0, 2, width(), fm.height() + 2), Qt::AlignHCenter, title);
  const QRectF box(8, fm.height() + 8, width() - 16, height() - 2 * fm.height() - 16);
  const auto fill = [](int count) {
    if (count <= 0) return QColor(245, 245, 245);
    if (count == 1) return QColor(190, 225, 190);
    if (count == 2) return QColor(130, 200, 140);
    return QColor(50, 160, 80);
  };
  p.setPen(QPen(QColor(150, 150, 150), 0.6));
  if (sphere) {
    // Equal-area cylindrical map: x longitude, y the z component of the corrected direction.
    for (const models::CoverageCell& c : map_.cells) {
      const double x0 = box.left() + c.phi0 / (2 * std::numbers::pi) * box.width();
      const double x1 = box.left() + c.phi1 / (2 * std::numbers::pi) * box.width();
      const double y0 = box.top() + (1.0 - c.z1) / 2.0 * box.height();
      const double y1 = box.top() + (1.0 - c.z0) / 2.0 * box.height();
      p.setBrush(fill(c.count));
      p.drawRect(QRectF(QPointF(x0, y0), QPointF(x1, y1)));
    }
    p.setPen(palette().text().color());
    p.drawText(QRectF(box.left(), box.bottom() + 2, box.width(), fm.height() + 2), Qt::AlignLeft,
               tr("longitude 0\u00b0"));
    p.drawText(QRectF(box.left(), box.bottom() + 2, box.width(), fm.height() + 2), Qt::AlignRight, tr("360\u00b0"));
    p.drawText(QRectF(box.left(), box.bottom() + 2, box.width(), fm.height() + 2), Qt::AlignHCenter,
               tr("top row: field along +z', bottom: \u2212z'"));
  } else {
    const double r = std::min(box.width(), box.height()) / 2.0 - 2;
    const QPointF c = box.center();
    for (const models::CoverageCell& cell : map_.cells) {
      p.setBrush(fill(cell.count));
      const int a0 = static_cast<int>(cell.phi0 * 180.0 / std::numbers::pi * 16);
      const int span = static_cast<int>((cell.phi1 - cell.phi0) * 180.0 / std::numbers::pi * 16);
      p.drawPie(QRectF(c.x() - r, c.y() - r, 2 * r, 2 * r), a0, span);
    }
  }
}

CalibrationLightsView::CalibrationLightsView(QWidget* parent) : QWidget(parent) {
  setSizePolicy(QSizePolicy::Preferred, QSizePolicy::Fixed);
}

void CalibrationLightsView::setLights(const std::array<models::MetricLight, 4>& lights, bool accepted) {
  lights_ = lights;
  accepted_ = accepted;
  updateGeometry();
  update();
}

QSize CalibrationLightsView::sizeHint() const {
  const QFontMetrics fm = fontMetrics();
  return {fm.horizontalAdvance(QStringLiteral("Fit error  100.0 %  (good < 4.5 %)")) + 40, (fm.height() + 8) * 5 + 4};
}

void CalibrationLightsView::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.setRenderHint(QPainter::Antialiasing);
  const QFontMetrics fm = p.fontMetrics();
  const int row = fm.height() + 8;
  const int nameW = fm.horizontalAdvance(QStringLiteral("Fit error ")) + 8;
  const int valueW = fm.horizontalAdvance(QStringLiteral("100.0 % ")) + 8;
  int y = 2;
  for (const models::MetricLight& m : lights_) {
    p.setPen(QPen(QColor(80, 80, 80), 1));
    p.setBrush(lightColour(m.colour));
    p.drawEllipse(QRectF(4, y + 2, row - 6, row - 6));
    p.setPen(palette().text().color());
    const QRect text(row + 4, y, width() - row - 4, row);
    p.drawText(text, Qt::AlignLeft | Qt::AlignVCenter, m.name);
    const QString v = m.colour == models::MetricLight::Colour::None
                          ? QStringLiteral("\u2013")
                          : QStringLiteral("%1 %").arg(QLocale().toString(m.value, 'f', 1));
    p.drawText(text.adjusted(nameW, 0, 0, 0), Qt::AlignLeft | Qt::AlignVCenter, v);
    p.setPen(palette().mid().color().darker(150));
    p.drawText(text.adjusted(nameW + valueW, 0, 0, 0), Qt::AlignLeft | Qt::AlignVCenter,
               tr("(good < %1 %)").arg(m.accept));
    y += row;
  }
  QFont bold = font();
  bold.setBold(true);
  p.setFont(bold);
  p.setPen(accepted_ ? QColor(30, 130, 50) : palette().text().color());
  p.drawText(QRect(4, y, width() - 8, row), Qt::AlignLeft | Qt::AlignVCenter,
             accepted_ ? tr("Acceptable: all four metrics good") : tr("Not acceptable yet"));
}

}  // namespace lodestone::app
