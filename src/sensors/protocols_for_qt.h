// The core protocol headers for Qt code. LineParser has a member function named `emit`, which is
// also Qt's (empty) signal keyword macro; the macro is suspended while the headers are read, so
// they can be included in any order with Qt headers.
#pragma once

#pragma push_macro("emit")
#undef emit
#include "protocols/parse_output.h"
#include "protocols/protocol_detector.h"
#include "protocols/protocol_registry.h"
#pragma pop_macro("emit")
