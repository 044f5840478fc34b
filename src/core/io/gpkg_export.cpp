// Site -> GeoPackage layers on top of io/gpkg_writer: picks the SRS, projects site metres to WGS84
// when geo-referenced, and names the attribute columns as the CSV export does.
#include "io/gpkg_export.h"

#include <functional>
#include <string>
#include <vector>

#include "io/db_export.h"
#include "io/file_access.h"
#include "io/fingerprint_csv.h"
#include "io/gpkg_writer.h"

namespace lodestone {

namespace {

// The SRS of the file and the projection of site points into it.
struct Frame {
  GpkgSrs srs;
  std::function<Point2(const Point2&)> to_srs;
};

Frame frame_of(const Site& site) {
  if (site.geo) {
    const GeoReference geo = *site.geo;
    return {gpkg_wgs84(), [geo](const Point2& p) {
              const LonLat ll = site_to_wgs84(geo, p);
              return Point2{ll.lon_deg, ll.lat_deg};
            }};
  }
  return {gpkg_site_metres(site.name), [](const Point2& p) { return p; }};
}

Polygon projected(const Frame& f, const Polygon& poly) {
  Polygon out;
  out.reserve(poly.size());
  for (const Point2& p : poly) out.push_back(f.to_srs(p));
  return out;
}

void write_shapes(GpkgWriter& w, const Frame& f, const Site& site) {
  w.begin_layer("rooms", "Rooms of " + site.name, GpkgGeometry::Polygon, f.srs.id,
                {{"name", GpkgType::Text}, {"area_m2", GpkgType::Real}});
  for (const Room& r : site.rooms)
    if (r.outline.size() >= 3) w.add_feature(projected(f, r.outline), {r.name, polygon_area(r.outline)});
  w.begin_layer("obstacles", "Obstacles (not surveyed) of " + site.name, GpkgGeometry::Polygon, f.srs.id,
                {{"area_m2", GpkgType::Real}});
  for (const Polygon& o : site.obstacles)
    if (o.size() >= 3) w.add_feature(projected(f, o), {polygon_area(o)});
}

// Builds the file at a temp path and renames it over `path` only once it is complete.
void write_atomically(const std::filesystem::path& path, const std::function<void(GpkgWriter&)>& fill) {
  require_parent_folder(path);
  const std::filesystem::path temp = temp_path_beside(path);
  try {
    {
      GpkgWriter w(temp);
      fill(w);
      w.finish();
    }
    replace_file(temp, path);
  } catch (...) {
    std::error_code ec;
    std::filesystem::remove(temp, ec);
    std::filesystem::path journal = temp;
    journal += "-journal";
    std::filesystem::remove(journal, ec);
    throw;
  }
}

}  // namespace

void export_gpkg(const std::filesystem::path& path, const SiteData& data) {
  const Site& site = data.site;
  const Frame f = frame_of(site);
  write_atomically(path, [&](GpkgWriter& w) {
    w.add_srs(f.srs);
    std::vector<GpkgColumn> cols{{"id", GpkgType::Integer},     {"x_m", GpkgType::Real},
                                 {"y_m", GpkgType::Real},       {"room", GpkgType::Text},
                                 {"n", GpkgType::Integer},      {"timestamp", GpkgType::Real},
                                 {"sensor_id", GpkgType::Text}, {"note", GpkgType::Text}};
    for (int k = 0; k < kComponentCount; ++k) cols.push_back({std::string(component_column(static_cast<Component>(k))), GpkgType::Real});
    for (int k = 0; k < kComponentCount; ++k)
      cols.push_back({"sd_" + std::string(component_column(static_cast<Component>(k))), GpkgType::Real});
    w.begin_layer("fingerprints", "Magnetic fingerprints of " + site.name + " (means and sds in uT)",
                  GpkgGeometry::Point, f.srs.id, std::move(cols));
    for (const Fingerprint& fp : data.fingerprints) {
      std::vector<GpkgValue> v{static_cast<std::int64_t>(fp.id), fp.position.x, fp.position.y, fp.room,
                               static_cast<std::int64_t>(fp.sample_count), fp.timestamp, fp.sensor_id, fp.note};
      for (double m : fp.mean) v.emplace_back(m);
      for (double s : fp.stddev) v.emplace_back(s);
      w.add_feature({f.to_srs(fp.position)}, v);
    }
    write_shapes(w, f, site);
  });
}

void export_grid_gpkg(const std::filesystem::path& path, const Site& site, const FieldGrid& grid) {
  const Frame f = frame_of(site);
  write_atomically(path, [&](GpkgWriter& w) {
    w.add_srs(f.srs);
    std::vector<GpkgColumn> cols{{"x_m", GpkgType::Real}, {"y_m", GpkgType::Real}};
    for (const FieldGridLayer& l : grid.layers) {
      cols.push_back({component_stem(l.component) + "_mean_uT", GpkgType::Real});
      cols.push_back({component_stem(l.component) + "_sd_uT", GpkgType::Real});
    }
    w.begin_layer("field_grid", "Gaussian-process field map of " + site.name + " (mean and sd in uT)",
                  GpkgGeometry::Point, f.srs.id, std::move(cols));
    for (std::size_t i = 0; i < grid.points.size(); ++i) {
      std::vector<GpkgValue> v{grid.points[i].x, grid.points[i].y};
      for (const FieldGridLayer& l : grid.layers) {
        v.emplace_back(l.mean_ut.at(i));
        v.emplace_back(l.sd_ut.at(i));
      }
      w.add_feature({f.to_srs(grid.points[i])}, v);
    }
    write_shapes(w, f, site);
  });
}

}  // namespace lodestone
