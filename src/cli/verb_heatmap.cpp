// `heatmap PROJECT -o FILE.png`: a site's field as an image (cell map or interpolated), as in the
// paper's Figures 7-10.
#include <charconv>
#include <iostream>

#include "cli_inputs.h"
#include "heatmap_png.h"
#include "verbs.h"

namespace lodestone::cli {

namespace {

int run(const Args& args) {
  const auto out = args.get("output");
  if (!out) throw UsageError("-o FILE.png is required");
  const Project project = load_input_project(args.positionals()[0]);
  const SiteData& sd = select_site(project, args.get("site"));
  HeatmapOptions o;
  const std::string key = args.get_or("component", "f");
  const auto c = component_from_key(key);
  if (!c) throw UsageError("--component must be one of x, y, z, f, hp, v, h");
  o.component = *c;
  o.interpolated = args.flag("interpolate");
  o.reversed = args.flag("reversed");
  o.show_points = !args.flag("hide-points");
  if (const auto range = args.get("range")) {
    const auto colon = range->find(':');
    double lo = 0, hi = 0;
    const bool ok = colon != std::string::npos &&
                    std::from_chars(range->data(), range->data() + colon, lo).ec == std::errc() &&
                    std::from_chars(range->data() + colon + 1, range->data() + range->size(), hi).ec == std::errc();
    if (!ok || !(hi > lo)) throw UsageError("--range expects LO:HI in uT with LO < HI, e.g. 30:70");
    o.lo = lo;
    o.hi = hi;
  }
  write_heatmap_image(sd, o, *out);
  std::cout << "wrote " << *out << "\n";
  return 0;
}

Verb heatmap_verb() {
  VerbSpec s;
  s.name = "heatmap";
  s.synopsis = "PROJECT -o FILE.png [options]";
  s.summary = "Draw a site's field map (cells or interpolated) with a legend in uT.";
  s.options = {{"output", "FILE", "image to write (.png)"},
               {"component", "x|y|z|f|hp|v|h", "component: X', Y', Z', F (default), H', tilt-compensated Z, H"},
               {"interpolate", "", "inverse-distance interpolation, masked to the surveyed rooms"},
               {"range", "LO:HI", "fixed colour range in uT (to compare surveys)"},
               {"reversed", "", "reverse the colour map"},
               {"hide-points", "", "do not mark the fingerprint positions"},
               {"site", "NAME", "site of the project"}};
  s.min_positionals = s.max_positionals = 1;
  return {s, run, 70};
}

const bool registered = register_verb(heatmap_verb());
}  // namespace

}  // namespace lodestone::cli
