// The automatic choice of the components Algorithm 1 compares for a live source: decided from what
// the source gives (gravity, a declared fixed orientation) and what the database holds, with a reason.
#pragma once

#include <QString>

#include "field/field_components.h"

namespace lodestone::models {

// What is known about a live source. Nothing can be known from the samples about the heading, so a
// fixed orientation is a declaration by whoever knows the device (the simulator knows its own).
struct SourceCapabilities {
  bool haveSample = false;        // before the first sample nothing is known about gravity
  bool gravity = false;           // the samples carry an accelerometer or an orientation
  bool orientationFixed = false;  // held at the survey's orientation, so sensor axes are comparable
  QString orientationWhy;         // shown in the reason, e.g. "the simulator holds the device level"
};

struct ComponentDecision {
  lodestone::ComponentSet set = lodestone::ComponentSet::F;
  QString reason;  // translated sentence(s) saying why, without naming the set itself
};

// X'Y'Z' only with a fixed orientation (they record the heading otherwise, DESIGN "Decisions");
// H, Z when gravity is known on both sides (tilt-compensated, heading-invariant); F otherwise.
ComponentDecision chooseComponents(const SourceCapabilities& source, bool databaseHasTilt);

}  // namespace lodestone::models
