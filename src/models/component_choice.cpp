// The automatic component rule, kept apart from the live model so its reasons can be tested and
// reused by any page that localizes (live, routes).
#include "component_choice.h"

#include <QCoreApplication>

namespace lodestone::models {

namespace {
QString tr(const char* s) { return QCoreApplication::translate("lodestone::models", s); }
}  // namespace

ComponentDecision chooseComponents(const SourceCapabilities& source, bool databaseHasTilt) {
  using lodestone::ComponentSet;
  if (source.orientationFixed) {
    const QString why = source.orientationWhy.isEmpty() ? tr("the device is held at the survey's orientation")
                                                        : source.orientationWhy;
    return {ComponentSet::XYZ, tr("Orientation fixed: %1, so the sensor axes point as they did during the "
                                  "survey.").arg(why)};
  }
  if (!source.haveSample)
    return {ComponentSet::F, tr("Waiting for the first sample to show whether the sensor reports gravity.")};
  if (source.gravity && databaseHasTilt)
    return {ComponentSet::HZ, tr("The sensor reports gravity, so the tilt-compensated horizontal and vertical "
                                 "components do not depend on how it is held.")};
  if (source.gravity)
    return {ComponentSet::F, tr("The sensor reports gravity, but the database was surveyed without it (it has "
                                "no tilt-compensated H, Z), so only the total intensity is comparable.")};
  return {ComponentSet::F, tr("The sensor reports no gravity, and only the total intensity does not depend "
                              "on the device's orientation.")};
}

}  // namespace lodestone::models
