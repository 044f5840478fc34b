// The verbs of lodestone-cli: each has a spec (for --help and the man page) and a run function
// returning the process exit code (0 ok, 1 failure, 2 usage error).
#pragma once

#include <string>
#include <vector>

#include "cli_args.h"

namespace lodestone::cli {

struct Verb {
  VerbSpec spec;
  int (*run)(const Args& args);
  int order = 100;  // position in the overview (lower first), then by name
};

// Verbs register themselves from their own file:
//   namespace { const bool registered = register_verb(my_verb()); }
bool register_verb(Verb verb);
// All registered verbs in overview order.
const std::vector<Verb>& all_verbs();

}  // namespace lodestone::cli
