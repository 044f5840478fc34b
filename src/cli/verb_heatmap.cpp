// `heatmap PROJECT -o FILE.png`: a site's field as an image (cell map, interpolated, GP mean or sd), as in the
// paper's Figures 7-10.
#include <cctype>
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
  std::string key = args.get_or("component", "f");
  for (char& ch : key) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));  // F or f
  const auto c = component_from_key(key);
  if (!c) throw UsageError("--component must be one of x, y, z, f, hp, v, h");
  o.component = *c;
  const std::string method = args.get_or("method", args.flag("interpolate") ? "idw" : "cells");
  if (method != "cells" && method != "idw" && method != "gp") throw UsageError("--method must be cells, idw or gp");
  if (args.flag("interpolate") && method != "idw") throw UsageError("--interpolate contradicts --method " + method);
  o.method = method == "idw" ? HeatmapOptions::Method::Idw
             : method == "gp" ? HeatmapOptions::Method::Gp : HeatmapOptions::Method::Cells;
  const std::string show = args.get_or("show", "mean");
  if (show != "mean" && show != "sd") throw UsageError("--show must be mean or sd");
  if (show == "sd" && method != "gp") throw UsageError("--show sd needs --method gp (only the GP map has an uncertainty)");
  o.show_sd = show == "sd";
  o.draw_plan = !args.flag("no-plan");
  o.reversed = args.flag("reversed");
  o.show_points = !args.flag("hide-points");
  if (const auto range = args.get("range")) {
    const auto lohi = number_pair(*range);
    if (!lohi || !(lohi->second > lohi->first)) throw UsageError("--range expects LO:HI in uT with LO < HI, e.g. 30:70");
    o.lo = lohi->first;
    o.hi = lohi->second;
  }
  if (const auto w = args.get("width")) {
    const double px = args.number("width", 1600);
    if (!(px >= 300 && px <= 20000) || px != static_cast<int>(px))
      throw UsageError("--width expects a whole number of pixels from 300 to 20000, got " + *w);
    o.width_px = static_cast<int>(px);
  }
  o.native = args.flag("native");
  if (o.native && args.get("width")) throw UsageError("--native sets the size from the plan; drop --width");
  write_heatmap_image(sd, o, *out);
  std::cout << "wrote " << *out << "\n";
  return 0;
}

Verb heatmap_verb() {
  VerbSpec s;
  s.name = "heatmap";
  s.synopsis = "PROJECT [--component F] [--method cells|idw|gp] [--show mean|sd] [--range MIN:MAX] [--width PX | --native] -o FILE.png";
  s.summary = "Draw a site's field map (cells, interpolated or Gaussian process, or the GP's sd) with a legend in uT.";
  s.options = {{"output", "FILE", "image to write (.png)"},
               {"component", "x|y|z|f|hp|v|h", "component: X', Y', Z', F (default), H', tilt-compensated Z, H"},
               {"method", "cells|idw|gp", "cell map (default, paper Figure 7), inverse-distance interpolation, or the Gaussian-process map, masked to the surveyed rooms"},
               {"show", "mean|sd", "with --method gp: the predicted field (default) or its sd in uT"},
               {"interpolate", "", "the same as --method idw"},
               {"range", "LO:HI", "fixed colour range in uT (to compare surveys)"},
               {"reversed", "", "reverse the colour map"},
               {"hide-points", "", "do not mark the fingerprint positions"},
               {"width", "PX", "image width in pixels (default 1600); text, legend and scale bar grow with it"},
               {"native", "", "the plan's own resolution (one pixel per plan pixel) instead of --width"},
               {"no-plan", "", "leave out the site's floor plan image"},
               {"site", "NAME", "site of the project"}};
  s.min_positionals = s.max_positionals = 1;
  return {s, run, 70};
}

const bool registered = register_verb(heatmap_verb());
}  // namespace

}  // namespace lodestone::cli
