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
};

const std::vector<Verb>& all_verbs();

Verb demo_verb();
Verb import_verb();
Verb export_verb();
Verb build_db_verb();
Verb evaluate_verb();
Verb localize_verb();
Verb heatmap_verb();

}  // namespace lodestone::cli
