// Export of one site's fingerprint database for other tools: CSV (the fingerprint CSV), JSON (site,
// rooms, fingerprints with every mean and std), GeoJSON (a FeatureCollection of Point features) and
// GeoPackage (io/gpkg_export.h).
#pragma once

#include <filesystem>
#include <iosfwd>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

#include "field/field_grid.h"
#include "survey/project.h"

namespace lodestone {

enum class ExportFormat { Csv, Json, GeoJson, GeoPackage };

// "csv", "json", "geojson", "gpkg" or "geopackage" (case-insensitive); nullopt otherwise.
std::optional<ExportFormat> export_format_from_name(std::string_view name);
// From a file extension: .csv, .json, .geojson, .gpkg.
std::optional<ExportFormat> export_format_for_path(const std::filesystem::path& path);

// GeoJSON of a site that has no geo-reference: RFC 7946 coordinates are longitude/latitude, and
// site metres written there put a building in the wrong hemisphere. The message says what to do.
class GeoReferenceRequired : public std::invalid_argument {
 public:
  explicit GeoReferenceRequired(const std::string& site_name);
};

// The stem of a component's column name ("F" of "F_uT"), for the grid's "<C>_mean_uT" columns.
std::string component_stem(Component c);

// The fingerprint CSV of io/fingerprint_csv.h.
void export_csv(std::ostream& out, const SiteData& site);

// {"format": "lodestone-site", "version": 1,
//  "site": {"name", "plan": {...}, "geo": {...} | null, "grid": {...}, "rooms": [{"name","outline":[[x,y]..]}],
//           "obstacles": [[[x,y]..]..]},
//  "fingerprints": [{"id","x","y","room","n","timestamp","sensor_id","note",
//                    "mean": {"X_uT".."H_uT"}, "sd": {...}}]}
// Unavailable values (NaN) are null. Pretty-printed with 2-space indent.
void export_json(std::ostream& out, const SiteData& site);

// RFC 7946 FeatureCollection; one Point per fingerprint, properties id, room, n and every mean
// ("X_uT".."H_uT", null when unavailable), coordinates WGS84 [lon, lat] (local projection about
// the geo origin, rotated as the GeoReference says), and a foreign member
// "lodestone": {"site", "coordinates": "wgs84"}. GeoReferenceRequired when site.geo is not set.
void export_geojson(std::ostream& out, const SiteData& site);

// Csv, Json, GeoJson (GeoPackage is a database file, not a stream: std::invalid_argument).
void export_site(std::ostream& out, const SiteData& site, ExportFormat format);
// Writes a temp file beside `path` and renames it over `path` (never a half-written export); any
// format, GeoPackage through io/gpkg_export.h.
void export_site(const std::filesystem::path& path, const SiteData& site, ExportFormat format);

// A field map on grid points (export --grid): per point x, y and, for each layer, its mean and sd
// under the names "<C>_mean_uT" and "<C>_sd_uT" (C: F, V (tilt-compensated Z), H, ... as in the
// fingerprint CSV's columns).
//   csv:     x_m, y_m, F_mean_uT, F_sd_uT, ...; one row per point.
//   json:    {"format": "lodestone-field-grid", "version": 1, "site", "spacing_m", "components": ["F", ..],
//             "points": [{"x", "y", "F_mean_uT", "F_sd_uT", ..}]}
//   geojson: a FeatureCollection of Points with those properties, coordinates as export_geojson
//            (GeoReferenceRequired without a geo-reference).
//   gpkg:    only to a path (io/gpkg_export.h export_grid_gpkg).
void export_grid(std::ostream& out, const Site& site, const FieldGrid& grid, ExportFormat format);
void export_grid(const std::filesystem::path& path, const Site& site, const FieldGrid& grid, ExportFormat format);

struct LonLat {
  double lon_deg = 0.0;
  double lat_deg = 0.0;
};
// A site point in WGS84: rotate site (x, y) into east/north (site +y is rotation_deg clockwise
// from north), then offset from the origin using the WGS84 ellipsoid's meridian and prime-vertical
// radii at the origin latitude. Accurate to centimetres over a building.
LonLat site_to_wgs84(const GeoReference& geo, const Point2& p);

}  // namespace lodestone
