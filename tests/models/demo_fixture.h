// Shared by the model tests: the built-in demo project, generated once per test program.
#pragma once

#include "sim/demo_site.h"

namespace lodestone::testing {

inline const lodestone::Project& demoProject() {
  static const lodestone::Project project = lodestone::make_demo_project();
  return project;
}

}  // namespace lodestone::testing
