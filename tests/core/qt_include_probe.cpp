// Built only by the core_rejects_qt_includes test, which expects this to FAIL to compile: the core
// target must not put Qt headers on the include path.
#include <QtCore/QString>
#include "field/field_components.h"
int probe() { return static_cast<int>(QString().size()); }
