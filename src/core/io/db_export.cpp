// Site database exports (CSV, JSON, GeoJSON) built on the fingerprint CSV and the JSON writer,
// the local site-metres -> WGS84 projection used by the GeoJSON and GeoPackage exports, and the
// dispatch by format (GeoPackage: io/gpkg_export.cpp).
#include "io/db_export.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <numbers>
#include <ostream>
#include <stdexcept>
#include <string>

#include "io/csv_writer.h"
#include "io/file_access.h"
#include "io/fingerprint_csv.h"
#include "io/gpkg_export.h"
#include "io/json_writer.h"

namespace lodestone {

namespace {

std::string lower(std::string_view s) {
  std::string out(s);
  std::transform(out.begin(), out.end(), out.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return out;
}

void write_components(JsonWriter& w, const ComponentValues& v) {
  w.begin_object();
  for (int k = 0; k < kComponentCount; ++k) w.key(component_column(static_cast<Component>(k))).value(v[static_cast<std::size_t>(k)]);
  w.end_object();
}

// RFC 7946 section 6.1 allows foreign members: this one tells readers which site and frame the
// coordinates are from.
void write_geojson_frame(JsonWriter& w, const Site& s) {
  if (!s.geo) throw GeoReferenceRequired(s.name);
  w.key("lodestone").begin_object().key("site").value(s.name).key("coordinates").value("wgs84").end_object();
}

void write_geojson_point(JsonWriter& w, const Site& s, const Point2& p) {
  const LonLat ll = site_to_wgs84(*s.geo, p);
  w.key("geometry").begin_object().key("type").value("Point").key("coordinates").begin_array();
  w.value(ll.lon_deg).value(ll.lat_deg);
  w.end_array().end_object();
}

void write_grid_values(JsonWriter& w, const FieldGrid& g, size_t i) {
  for (const FieldGridLayer& l : g.layers) {
    const std::string stem = component_stem(l.component);
    w.key(stem + "_mean_uT").value(l.mean_ut[i]);
    w.key(stem + "_sd_uT").value(l.sd_ut[i]);
  }
}

void write_polygon(JsonWriter& w, const Polygon& poly) {
  w.begin_array();
  for (const Point2& p : poly) w.begin_array().value(p.x).value(p.y).end_array();
  w.end_array();
}

}  // namespace

GeoReferenceRequired::GeoReferenceRequired(const std::string& site_name)
    : std::invalid_argument("site '" + site_name + "' has no geo-reference, and GeoJSON coordinates are longitude/"
                            "latitude: give one with --georef LAT,LON,BEARING_DEG (the site origin and the "
                            "bearing of its +y axis from north) or on the Floor plan page (Geo-reference...), "
                            "or export --format gpkg, which keeps site metres in a local CRS") {}

std::string component_stem(Component c) {
  std::string col(component_column(c));
  return col.substr(0, col.size() - 3);
}

std::optional<ExportFormat> export_format_from_name(std::string_view name) {
  const std::string n = lower(name);
  if (n == "csv") return ExportFormat::Csv;
  if (n == "json") return ExportFormat::Json;
  if (n == "geojson") return ExportFormat::GeoJson;
  if (n == "gpkg" || n == "geopackage") return ExportFormat::GeoPackage;
  return std::nullopt;
}

std::optional<ExportFormat> export_format_for_path(const std::filesystem::path& path) {
  const std::string ext = path.extension().string();
  if (ext.size() < 2) return std::nullopt;
  return export_format_from_name(std::string_view(ext).substr(1));
}

void export_csv(std::ostream& out, const SiteData& site) {
  write_fingerprint_csv(out, site.site.name, site.fingerprints);
}

void export_json(std::ostream& out, const SiteData& data) {
  const Site& s = data.site;
  JsonWriter w(2);
  w.begin_object();
  w.key("format").value("lodestone-site");
  w.key("version").value(1);
  w.key("site").begin_object();
  w.key("name").value(s.name);
  w.key("plan").begin_object()
      .key("image_path").value(s.plan.image_path)
      .key("width_px").value(s.plan.width_px)
      .key("height_px").value(s.plan.height_px)
      .key("metres_per_pixel").value(s.plan.metres_per_pixel)
      .key("origin_u_px").value(s.plan.origin_u_px)
      .key("origin_v_px").value(s.plan.origin_v_px)
      .key("rotation_deg").value(s.plan.rotation_deg)  // site +x axis, degrees CCW from image right
      .end_object();
  w.key("geo");
  if (s.geo) {
    w.begin_object()
        .key("origin_lat_deg").value(s.geo->origin_lat_deg)
        .key("origin_lon_deg").value(s.geo->origin_lon_deg)
        .key("rotation_deg").value(s.geo->rotation_deg)
        .end_object();
  } else {
    w.null();
  }
  w.key("grid").begin_object().key("cell_m").value(s.grid_cell_m).key("origin");
  w.begin_array().value(s.grid_origin.x).value(s.grid_origin.y).end_array().end_object();
  w.key("rooms").begin_array();
  for (const Room& r : s.rooms) {
    w.begin_object().key("name").value(r.name).key("outline");
    write_polygon(w, r.outline);
    w.end_object();
  }
  w.end_array();
  w.key("obstacles").begin_array();
  for (const Polygon& o : s.obstacles) write_polygon(w, o);
  w.end_array();
  w.end_object();  // site

  w.key("fingerprints").begin_array();
  for (const Fingerprint& fp : data.fingerprints) {
    w.begin_object()
        .key("id").value(fp.id)
        .key("x").value(fp.position.x)
        .key("y").value(fp.position.y)
        .key("room").value(fp.room)
        .key("n").value(fp.sample_count)
        .key("timestamp").value(fp.timestamp)
        .key("sensor_id").value(fp.sensor_id)
        .key("note").value(fp.note);
    w.key("mean");
    write_components(w, fp.mean);
    w.key("sd");
    write_components(w, fp.stddev);
    w.end_object();
  }
  w.end_array();
  w.end_object();
  out << w.str() << '\n';
}

LonLat site_to_wgs84(const GeoReference& geo, const Point2& p) {
  constexpr double kA = 6378137.0;              // WGS84 semi-major axis, m
  constexpr double kE2 = 6.69437999014e-3;      // first eccentricity squared
  const double deg = std::numbers::pi / 180.0;
  const double r = geo.rotation_deg * deg;
  // Site +y points rotation_deg clockwise from north; site +x is 90 deg clockwise from that.
  const double east = p.x * std::cos(r) + p.y * std::sin(r);
  const double north = -p.x * std::sin(r) + p.y * std::cos(r);
  const double phi = geo.origin_lat_deg * deg;
  const double s2 = std::sin(phi) * std::sin(phi);
  const double meridian = kA * (1 - kE2) / std::pow(1 - kE2 * s2, 1.5);
  const double prime_vertical = kA / std::sqrt(1 - kE2 * s2);
  return LonLat{geo.origin_lon_deg + east / (prime_vertical * std::cos(phi)) / deg,
                geo.origin_lat_deg + north / meridian / deg};
}

void export_geojson(std::ostream& out, const SiteData& data) {
  const Site& s = data.site;
  JsonWriter w(2);
  w.begin_object();
  w.key("type").value("FeatureCollection");
  write_geojson_frame(w, s);
  w.key("features").begin_array();
  for (const Fingerprint& fp : data.fingerprints) {
    w.begin_object().key("type").value("Feature");
    write_geojson_point(w, s, fp.position);
    w.key("properties").begin_object().key("id").value(fp.id).key("room").value(fp.room).key("n").value(fp.sample_count);
    for (int k = 0; k < kComponentCount; ++k)
      w.key(component_column(static_cast<Component>(k))).value(fp.mean[static_cast<std::size_t>(k)]);
    w.end_object().end_object();
  }
  w.end_array();
  w.end_object();
  out << w.str() << '\n';
}

void export_grid(std::ostream& out, const Site& site, const FieldGrid& g, ExportFormat format) {
  if (format == ExportFormat::GeoPackage) throw std::invalid_argument("a GeoPackage is written to a file, not a stream");
  for (const FieldGridLayer& l : g.layers)
    if (l.mean_ut.size() != g.points.size() || l.sd_ut.size() != g.points.size())
      throw std::logic_error("a grid layer does not have one value per point");
  if (format == ExportFormat::Csv) {
    std::vector<std::string> row{"x_m", "y_m"};
    for (const FieldGridLayer& l : g.layers) {
      row.push_back(component_stem(l.component) + "_mean_uT");
      row.push_back(component_stem(l.component) + "_sd_uT");
    }
    write_csv_row(out, row);
    for (size_t i = 0; i < g.points.size(); ++i) {
      row = {csv_number(g.points[i].x), csv_number(g.points[i].y)};
      for (const FieldGridLayer& l : g.layers) {
        row.push_back(csv_number(l.mean_ut[i]));
        row.push_back(csv_number(l.sd_ut[i]));
      }
      write_csv_row(out, row);
    }
    return;
  }
  JsonWriter w(2);
  w.begin_object();
  if (format == ExportFormat::Json) {
    w.key("format").value("lodestone-field-grid");
    w.key("version").value(1);
    w.key("site").value(site.name);
    w.key("spacing_m").value(g.spacing_m);
    w.key("components").begin_array();
    for (const FieldGridLayer& l : g.layers) w.value(component_stem(l.component));
    w.end_array();
    w.key("points").begin_array();
    for (size_t i = 0; i < g.points.size(); ++i) {
      w.begin_object().key("x").value(g.points[i].x).key("y").value(g.points[i].y);
      write_grid_values(w, g, i);
      w.end_object();
    }
    w.end_array();
  } else {
    w.key("type").value("FeatureCollection");
    write_geojson_frame(w, site);
    w.key("features").begin_array();
    for (size_t i = 0; i < g.points.size(); ++i) {
      w.begin_object().key("type").value("Feature");
      write_geojson_point(w, site, g.points[i]);
      w.key("properties").begin_object().key("x_m").value(g.points[i].x).key("y_m").value(g.points[i].y);
      write_grid_values(w, g, i);
      w.end_object().end_object();
    }
    w.end_array();
  }
  w.end_object();
  out << w.str() << '\n';
}

void export_grid(const std::filesystem::path& path, const Site& site, const FieldGrid& grid, ExportFormat format) {
  if (format == ExportFormat::GeoPackage) {
    export_grid_gpkg(path, site, grid);
    return;
  }
  if (format == ExportFormat::GeoJson && !site.geo) throw GeoReferenceRequired(site.name);
  write_file_atomically(path, [&](std::ostream& out) { export_grid(out, site, grid, format); });
}

void export_site(std::ostream& out, const SiteData& site, ExportFormat format) {
  switch (format) {
    case ExportFormat::Csv: export_csv(out, site); return;
    case ExportFormat::Json: export_json(out, site); return;
    case ExportFormat::GeoJson: export_geojson(out, site); return;
    case ExportFormat::GeoPackage: break;
  }
  throw std::invalid_argument("a GeoPackage is written to a file, not a stream");
}

void export_site(const std::filesystem::path& path, const SiteData& site, ExportFormat format) {
  if (format == ExportFormat::GeoPackage) {
    export_gpkg(path, site);
    return;
  }
  if (format == ExportFormat::GeoJson && !site.site.geo) throw GeoReferenceRequired(site.site.name);
  write_file_atomically(path, [&](std::ostream& out) { export_site(out, site, format); });
}

}  // namespace lodestone
