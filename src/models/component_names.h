// User-facing names of field components and component sets, shared by every model so a column
// header, a combo box entry and a legend title say the same thing.
#pragma once

#include <QList>
#include <QString>

#include "field/field_components.h"

namespace lodestone::models {

// The components a user can pick for display, in menu order: F, X', Y', Z', H', Z, H.
QList<lodestone::Component> displayComponents();
QString componentLabel(lodestone::Component c);        // "F", "X'", "Z" ...
QString componentDescription(lodestone::Component c);  // "total intensity |B|" ... (translated)
// The components Algorithm 1 compares for a set: "F", "H, Z" (tilt known) or "H', Z'", "X', Y', Z'".
QString componentSetLabel(lodestone::ComponentSet s, bool tiltAvailable);
inline QString fieldUnit() { return QStringLiteral("\u00b5T"); }

}  // namespace lodestone::models
