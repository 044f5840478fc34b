// Component names: the core's ASCII names, with translated descriptions for tooltips.
#include "component_names.h"

#include <QCoreApplication>

#include "fingerprint/fingerprint_db.h"

namespace lodestone::models {

QList<Component> displayComponents() {
  return {Component::F, Component::Xs, Component::Ys, Component::Zs, Component::Hs, Component::V, Component::H};
}

QString componentLabel(Component c) {
  const std::string_view n = component_name(c);
  return QString::fromUtf8(n.data(), static_cast<qsizetype>(n.size()));
}

QString componentDescription(Component c) {
  auto tr = [](const char* s) { return QCoreApplication::translate("lodestone::models", s); };
  switch (c) {
    case Component::F: return tr("total intensity |B|, independent of how the device is held");
    case Component::Xs: return tr("sensor x axis (depends on heading)");
    case Component::Ys: return tr("sensor y axis (depends on heading)");
    case Component::Zs: return tr("sensor z axis (vertical when the device is held level)");
    case Component::Hs: return tr("sensor-frame horizontal sqrt(X'\u00b2 + Y'\u00b2), heading-invariant when level");
    case Component::V: return tr("tilt-compensated vertical component (needs gravity)");
    case Component::H: return tr("tilt-compensated horizontal component (needs gravity)");
  }
  return {};
}

QString componentSetLabel(ComponentSet s, bool tiltAvailable) {
  QStringList names;
  for (Component c : components_for(s, tiltAvailable)) names << componentLabel(c);
  return names.join(QStringLiteral(", "));
}

}  // namespace lodestone::models
