// A minimal OGC GeoPackage 1.3 writer over SQLite: the three required tables, feature layers of 2-D
// points or polygons with typed attribute columns, and the standard geometry blob (GP header + WKB).
// Written by hand instead of through GDAL so the program does not carry GDAL for one export; the
// tests read every file it writes with GDAL's ogrinfo.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <variant>
#include <vector>

#include "survey/geometry.h"

namespace lodestone {

// One row of gpkg_spatial_ref_sys.
struct GpkgSrs {
  int id = 0;
  std::string name;
  std::string organization;
  int organization_id = 0;
  std::string definition;  // OGC WKT
  std::string description;
};
// EPSG:4326, x = longitude, y = latitude in degrees.
GpkgSrs gpkg_wgs84();
// A local engineering CRS in metres, x east and y north of the site origin as drawn: a site that
// has no geo-reference still opens in a GIS at its true scale.
GpkgSrs gpkg_site_metres(const std::string& site_name);

enum class GpkgType { Integer, Real, Text };
struct GpkgColumn {
  std::string name;
  GpkgType type = GpkgType::Real;
};
// A cell: NULL, an integer, a real (NaN is written as NULL) or text.
using GpkgValue = std::variant<std::monostate, std::int64_t, double, std::string>;

enum class GpkgGeometry { Point, Polygon };

// The standard GeoPackage binary geometry (little-endian header with srs_id, an xy envelope for
// polygons, then ISO WKB). A polygon ring is closed here when its last vertex is not its first.
std::vector<std::uint8_t> gpkg_point_blob(int srs_id, const Point2& p);
std::vector<std::uint8_t> gpkg_polygon_blob(int srs_id, const Polygon& ring);

// Writes a new GeoPackage at `path` (replaced if it exists). Everything is one transaction, so a
// failure leaves no half-written layers; the caller writes to a temp file and renames it.
class GpkgWriter {
 public:
  explicit GpkgWriter(const std::filesystem::path& path);
  ~GpkgWriter();
  GpkgWriter(const GpkgWriter&) = delete;
  GpkgWriter& operator=(const GpkgWriter&) = delete;

  void add_srs(const GpkgSrs& srs);  // the three required rows are always there
  // Starts a feature table `name` (fid, geom, then `columns`), registered in gpkg_contents and
  // gpkg_geometry_columns. Ends the previous layer.
  void begin_layer(const std::string& name, const std::string& description, GpkgGeometry geometry, int srs_id,
                   std::vector<GpkgColumn> columns);
  // One feature of the current layer: for a point layer `geometry` is its one vertex, for a polygon
  // layer the outer ring (at least 3 vertices). `values` in the order of the layer's columns.
  // Coordinates are in the layer's SRS.
  void add_feature(const Polygon& geometry, const std::vector<GpkgValue>& values);
  // Ends the last layer (its extent into gpkg_contents), commits and closes the file.
  void finish();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace lodestone
