// `demo [--out DIR]`: the built-in demo site end to end without a window: the project file, the
// Table IX/X evaluation, the F heatmap and a report, written to DIR.
#include <cctype>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "cli_tables.h"
#include "heatmap_png.h"
#include "io/project_file.h"
#include "sim/demo_site.h"
#include "verbs.h"

namespace lodestone::cli {

namespace fs = std::filesystem;

namespace {

// A site name as a file name scripts need not quote: letters and digits, other runs as one '-'
// ("House (re-survey)" -> "House-re-survey").
std::string file_stem(const std::string& name) {
  std::string out;
  for (unsigned char c : name) {
    if (std::isalnum(c))
      out += static_cast<char>(c);
    else if (!out.empty() && out.back() != '-')
      out += '-';
  }
  while (!out.empty() && out.back() == '-') out.pop_back();
  return out.empty() ? "site" : out;
}

int run(const Args& args) {
  const fs::path dir = args.get_or("out", "lodestone-demo");
  fs::create_directories(dir);
  DemoOptions o;
  o.seed = static_cast<std::uint64_t>(args.number("seed", 1));
  const Project project = make_demo_project(o);
  const fs::path project_path = dir / "demo.lodestone";
  save_project(project, project_path);

  std::ostringstream text;
  JsonWriter json(2);
  json.begin_object().key("project").value(project_path.string()).key("sites").begin_array();
  std::vector<std::string> written;  // the heatmaps, one per site, for the final line
  for (const SiteData& sd : project.sites) {
    const FingerprintDb db(sd.fingerprints, sd.site);
    json.begin_object().key("site").value(sd.site.name).key("fingerprints").value(db.size());
    for (bool room_known : {false, true}) {
      if (room_known && sd.site.rooms.size() < 2) continue;  // one room: Table X equals Table IX
      std::vector<TableColumn> cols;
      json.key(room_known ? "table_x" : "table_ix").begin_object();
      for (auto set : {ComponentSet::F, ComponentSet::HZ, ComponentSet::XYZ}) {
        LocalizerParams p;
        p.model.components = set;
        const auto r = evaluate_fingerprints(db, p, Protocol::LeaveOneOut, room_known);
        cols.push_back({set_title(set), r.summary});
        json.key(component_set_key(set)).begin_object();
        write_summary(json, r.summary);
        json.end_object();
      }
      json.end_object();
      print_table(text, std::string(room_known ? "Table X " : "Table IX ") + sd.site.name + ": " +
                            std::to_string(db.size()) + " fingerprints, sigma 2.00 uT, protocol loo" +
                            (room_known ? ", room known" : ""),
                  cols);
      text << "\n";
    }
    json.end_object();
    const fs::path png = dir / (sd.site.name == "House" ? "heatmap-F.png" : "heatmap-F-" + file_stem(sd.site.name) + ".png");
    write_heatmap_image(sd, HeatmapOptions{}, png.string());
    written.push_back(png.string());
  }
  json.end_array().end_object();
  std::cout << text.str();
  {
    std::ofstream report(dir / "report.md");
    report << "# Lodestone demo report\n\nProject: `" << project_path.string()
           << "` (synthetic house, seed " << o.seed << ").\n\n```\n" << text.str() << "```\n\n![F](heatmap-F.png)\n";
    std::ofstream(dir / "evaluation.json") << json.str() << "\n";
  }
  std::cout << "wrote " << project_path.string();
  for (const std::string& f : written) std::cout << ", " << f;
  std::cout << ", " << (dir / "report.md").string() << " and " << (dir / "evaluation.json").string() << "\n";
  return 0;
}

Verb demo_verb() {
  VerbSpec s;
  s.name = "demo";
  s.synopsis = "[--out DIR]";
  s.summary = "Build the demo site, evaluate it and write its project, heatmap and report.";
  s.options = {{"out", "DIR", "output folder (default ./lodestone-demo)"},
               {"seed", "N", "seed of the synthetic building (default 1)"}};
  return {s, run, 10};
}

const bool registered = register_verb(demo_verb());
}  // namespace

}  // namespace lodestone::cli
