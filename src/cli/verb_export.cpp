// `export PROJECT --format csv|json|geojson|gpkg -o FILE`: the fingerprint database for other
// tools, or with `--grid gp` the site's GP field map (mean and sd) on a regular grid. `--georef`
// places a site that has none on the globe for this export (the project is not changed).
#include <cmath>
#include <filesystem>
#include <iostream>

#include "cli_inputs.h"
#include "gpmap/gp_grid.h"
#include "io/db_export.h"
#include "verbs.h"

namespace lodestone::cli {

namespace {

GeoReference parse_georef(const std::string& text) {
  const auto v = number_list(text, 3);
  if (!v) throw UsageError("--georef must be LAT,LON,BEARING_DEG (three numbers, e.g. 51.2194,4.4025,30)");
  const double lat = (*v)[0], lon = (*v)[1], bearing = (*v)[2];
  // Not near the poles: the local projection of io/db_export.h divides by cos(latitude).
  if (std::abs(lat) > 89.0) throw UsageError("--georef: the latitude must be within -89..89 degrees");
  if (std::abs(lon) > 180.0) throw UsageError("--georef: the longitude must be within -180..180 degrees");
  return GeoReference{lat, lon, std::fmod(std::fmod(bearing, 360.0) + 360.0, 360.0)};
}

int run(const Args& args) {
  const auto out = args.get("output");
  const auto format = args.get("format");
  if (!out || !format) throw UsageError("--format and -o FILE are required");
  const auto grid = args.get("grid");
  if (grid && *grid != "gp") throw UsageError("--grid must be gp (the Gaussian-process map)");
  if (!grid && args.get("spacing")) throw UsageError("--spacing needs --grid gp");
  const double spacing = args.number("spacing", 0.5);
  if (!(spacing > 0)) throw UsageError("--spacing must be a positive number of metres");
  const auto fmt = export_format_from_name(*format);
  if (!fmt) throw UsageError("--format must be csv, json, geojson or gpkg");
  std::optional<GeoReference> georef;
  if (const auto g = args.get("georef")) georef = parse_georef(*g);
  const Project project = load_input_project(args.positionals()[0]);
  SiteData sd = select_site(project, args.get("site"));
  if (georef) sd.site.geo = georef;
  const char* frame = "";
  if (*fmt == ExportFormat::GeoPackage) frame = sd.site.geo ? " (WGS 84)" : " (site metres, local CRS)";
  if (!grid) {
    export_site(std::filesystem::path(*out), sd, *fmt);
    std::cout << "wrote " << *out << ": " << sd.fingerprints.size() << " fingerprints of " << sd.site.name;
    if (*fmt == ExportFormat::GeoPackage)
      std::cout << ", " << sd.site.rooms.size() << (sd.site.rooms.size() == 1 ? " room, " : " rooms, ")
                << sd.site.obstacles.size() << (sd.site.obstacles.size() == 1 ? " obstacle" : " obstacles") << frame;
    std::cout << "\n";
    return 0;
  }
  if (*fmt == ExportFormat::GeoJson && !sd.site.geo) throw GeoReferenceRequired(sd.site.name);  // before the fit
  const FieldGrid g = gp_field_grid(sd, spacing);
  export_grid(std::filesystem::path(*out), sd.site, g, *fmt);
  std::string comps;
  for (const auto& l : g.layers) comps += (comps.empty() ? "" : ", ") + std::string(component_name(l.component));
  std::cout << "wrote " << *out << ": " << g.points.size() << " grid points of " << sd.site.name << " every "
            << spacing << " m, GP mean and sd of " << comps << frame << "\n";
  return 0;
}

Verb export_verb() {
  VerbSpec s;
  s.name = "export";
  s.synopsis = "PROJECT --format csv|json|geojson|gpkg -o FILE [--georef LAT,LON,BEARING_DEG] [--grid gp --spacing M]";
  s.summary = "Export a site's fingerprint database, or its GP field map on a grid, as CSV, JSON, GeoJSON or GeoPackage.";
  s.options = {{"format", "csv|json|geojson|gpkg", "output format (gpkg: GeoPackage with rooms and obstacles)"},
               {"output", "FILE", "file to write"},
               {"site", "NAME", "site of the project (default: the first with fingerprints)"},
               {"georef", "LAT,LON,BEARING_DEG", "geo-reference for this export: site origin and bearing of +y from north"},
               {"grid", "gp", "export the site's Gaussian-process map (mean and sd) on grid points instead"},
               {"spacing", "M", "with --grid: metres between grid points over the walkable area (default 0.5)"}};
  s.min_positionals = s.max_positionals = 1;
  return {s, run, 30};
}

const bool registered = register_verb(export_verb());
}  // namespace

}  // namespace lodestone::cli
