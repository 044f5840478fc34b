// GeoPackage tables and geometry blobs (OGC 12-128r18, GeoPackage 1.3): requirements 10-22 for the
// required tables, 19 and clause 2.1.3 for the binary geometry header.
#include "io/gpkg_writer.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <system_error>
#include <type_traits>

#include "io/sqlite_db.h"

namespace lodestone {

namespace {

static_assert(std::endian::native == std::endian::little, "the blobs are written little-endian as the host stores them");

constexpr int kApplicationId = 0x47504B47;  // "GPKG"
constexpr int kUserVersion = 10300;         // GeoPackage 1.3.0

void put_u32(std::vector<std::uint8_t>& out, std::uint32_t v) {
  std::uint8_t b[4];
  std::memcpy(b, &v, 4);
  out.insert(out.end(), b, b + 4);
}

void put_f64(std::vector<std::uint8_t>& out, double v) {
  std::uint8_t b[8];
  std::memcpy(b, &v, 8);
  out.insert(out.end(), b, b + 8);
}

// "GP", version 0, flags (bit 0: little-endian; bits 1-3: envelope code, 1 = [minx, maxx, miny, maxy]).
void put_header(std::vector<std::uint8_t>& out, int srs_id, bool envelope) {
  out.push_back('G');
  out.push_back('P');
  out.push_back(0);
  out.push_back(static_cast<std::uint8_t>(0x01 | (envelope ? 0x02 : 0x00)));
  put_u32(out, static_cast<std::uint32_t>(srs_id));
}

std::string sql_identifier(const std::string& identifier) {
  std::string q = "\"";
  for (char c : identifier) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

const char* sql_type(GpkgType t) {
  switch (t) {
    case GpkgType::Integer: return "INTEGER";
    case GpkgType::Real: return "REAL";
    case GpkgType::Text: return "TEXT";
  }
  return "TEXT";
}

bool finite_point(const Point2& p) { return std::isfinite(p.x) && std::isfinite(p.y); }

}  // namespace

GpkgSrs gpkg_wgs84() {
  return {4326, "WGS 84 geodetic", "EPSG", 4326,
          "GEOGCS[\"WGS 84\",DATUM[\"WGS_1984\",SPHEROID[\"WGS 84\",6378137,298.257223563,AUTHORITY[\"EPSG\",\"7030\"]],"
          "AUTHORITY[\"EPSG\",\"6326\"]],PRIMEM[\"Greenwich\",0,AUTHORITY[\"EPSG\",\"8901\"]],UNIT[\"degree\","
          "0.0174532925199433,AUTHORITY[\"EPSG\",\"9122\"]],"
          "AUTHORITY[\"EPSG\",\"4326\"]]",
          "longitude/latitude coordinates in decimal degrees on the WGS 84 spheroid"};
}

GpkgSrs gpkg_site_metres(const std::string& site_name) {
  // An id outside the EPSG range so no reader mistakes it for a registered CRS.
  std::string wkt_name = "Lodestone site frame: " + site_name;
  std::replace(wkt_name.begin(), wkt_name.end(), '"', '\'');
  return {100000, "Lodestone site metres", "LODESTONE", 1,
          "LOCAL_CS[\"" + wkt_name + "\",LOCAL_DATUM[\"Site origin\",32767],UNIT[\"metre\",1,AUTHORITY[\"EPSG\",\"9001\"]],"
          "AXIS[\"X\",EAST],AXIS[\"Y\",NORTH]]",
          "metres from the site origin, x to the right and y up on the floor plan; the site has no geo-reference"};
}

std::vector<std::uint8_t> gpkg_point_blob(int srs_id, const Point2& p) {
  std::vector<std::uint8_t> out;
  out.reserve(8 + 21);
  put_header(out, srs_id, false);
  out.push_back(1);  // WKB little-endian
  put_u32(out, 1);   // Point
  put_f64(out, p.x);
  put_f64(out, p.y);
  return out;
}

std::vector<std::uint8_t> gpkg_polygon_blob(int srs_id, const Polygon& ring) {
  if (ring.size() < 3) throw std::invalid_argument("a polygon needs at least 3 vertices");
  Polygon closed = ring;
  if (closed.front().x != closed.back().x || closed.front().y != closed.back().y) closed.push_back(closed.front());
  double min_x = closed[0].x, max_x = closed[0].x, min_y = closed[0].y, max_y = closed[0].y;
  for (const Point2& p : closed) {
    min_x = std::min(min_x, p.x);
    max_x = std::max(max_x, p.x);
    min_y = std::min(min_y, p.y);
    max_y = std::max(max_y, p.y);
  }
  std::vector<std::uint8_t> out;
  out.reserve(8 + 32 + 13 + 16 * closed.size());
  put_header(out, srs_id, true);
  put_f64(out, min_x);
  put_f64(out, max_x);
  put_f64(out, min_y);
  put_f64(out, max_y);
  out.push_back(1);
  put_u32(out, 3);  // Polygon
  put_u32(out, 1);  // one ring
  put_u32(out, static_cast<std::uint32_t>(closed.size()));
  for (const Point2& p : closed) {
    put_f64(out, p.x);
    put_f64(out, p.y);
  }
  return out;
}

struct GpkgWriter::Impl {
  SqliteDb db;
  std::unique_ptr<SqliteTransaction> tx;
  // The layer being written.
  std::string layer;
  GpkgGeometry geometry = GpkgGeometry::Point;
  int srs_id = 0;
  std::size_t columns = 0;
  std::unique_ptr<SqliteStatement> insert;
  double min_x = 0, max_x = 0, min_y = 0, max_y = 0;
  bool any = false;

  explicit Impl(const std::filesystem::path& path) : db(path, SqliteDb::Mode::Create) {}

  void end_layer() {
    if (layer.empty()) return;
    insert.reset();
    SqliteStatement st = db.prepare("UPDATE gpkg_contents SET min_x = ?1, min_y = ?2, max_x = ?3, max_y = ?4 WHERE table_name = ?5");
    if (any) {
      st.bind(1, min_x).bind(2, min_y).bind(3, max_x).bind(4, max_y);
    } else {
      st.bind_null(1).bind_null(2).bind_null(3).bind_null(4);
    }
    st.bind(5, layer).run();
    layer.clear();
  }
};

GpkgWriter::GpkgWriter(const std::filesystem::path& path) {
  std::error_code ec;
  std::filesystem::remove(path, ec);  // a stale file would keep its old tables
  impl_ = std::make_unique<Impl>(path);
  SqliteDb& db = impl_->db;
  db.exec("PRAGMA application_id = " + std::to_string(kApplicationId) + "; PRAGMA user_version = " +
          std::to_string(kUserVersion) + ";");
  impl_->tx = std::make_unique<SqliteTransaction>(db);
  db.exec(R"sql(
CREATE TABLE gpkg_spatial_ref_sys (
  srs_name TEXT NOT NULL, srs_id INTEGER NOT NULL PRIMARY KEY, organization TEXT NOT NULL,
  organization_coordsys_id INTEGER NOT NULL, definition TEXT NOT NULL, description TEXT);
CREATE TABLE gpkg_contents (
  table_name TEXT NOT NULL PRIMARY KEY, data_type TEXT NOT NULL, identifier TEXT UNIQUE,
  description TEXT DEFAULT '', last_change DATETIME NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%fZ','now')),
  min_x DOUBLE, min_y DOUBLE, max_x DOUBLE, max_y DOUBLE, srs_id INTEGER,
  CONSTRAINT fk_gc_r_srs_id FOREIGN KEY (srs_id) REFERENCES gpkg_spatial_ref_sys(srs_id));
CREATE TABLE gpkg_geometry_columns (
  table_name TEXT NOT NULL, column_name TEXT NOT NULL, geometry_type_name TEXT NOT NULL,
  srs_id INTEGER NOT NULL, z TINYINT NOT NULL, m TINYINT NOT NULL,
  CONSTRAINT pk_geom_cols PRIMARY KEY (table_name, column_name),
  CONSTRAINT uk_gc_table_name UNIQUE (table_name),
  CONSTRAINT fk_gc_tn FOREIGN KEY (table_name) REFERENCES gpkg_contents(table_name),
  CONSTRAINT fk_gc_srs FOREIGN KEY (srs_id) REFERENCES gpkg_spatial_ref_sys (srs_id));
INSERT INTO gpkg_spatial_ref_sys VALUES
  ('Undefined cartesian SRS', -1, 'NONE', -1, 'undefined', 'undefined cartesian coordinate reference system'),
  ('Undefined geographic SRS', 0, 'NONE', 0, 'undefined', 'undefined geographic coordinate reference system');
)sql");
}

GpkgWriter::~GpkgWriter() = default;

void GpkgWriter::add_srs(const GpkgSrs& srs) {
  SqliteStatement st = impl_->db.prepare(
      "INSERT OR REPLACE INTO gpkg_spatial_ref_sys(srs_name, srs_id, organization, organization_coordsys_id, "
      "definition, description) VALUES (?1, ?2, ?3, ?4, ?5, ?6)");
  st.bind(1, srs.name).bind(2, srs.id).bind(3, srs.organization).bind(4, srs.organization_id)
      .bind(5, srs.definition).bind(6, srs.description).run();
}

void GpkgWriter::begin_layer(const std::string& name, const std::string& description, GpkgGeometry geometry,
                             int srs_id, std::vector<GpkgColumn> columns) {
  Impl& m = *impl_;
  m.end_layer();
  std::string ddl = "CREATE TABLE " + sql_identifier(name) + " (fid INTEGER PRIMARY KEY AUTOINCREMENT NOT NULL, geom " +
                    (geometry == GpkgGeometry::Point ? "POINT" : "POLYGON");
  std::string cols = "geom", params = "?1";
  for (std::size_t i = 0; i < columns.size(); ++i) {
    ddl += ", " + sql_identifier(columns[i].name) + " " + sql_type(columns[i].type);
    cols += ", " + sql_identifier(columns[i].name);
    params += ", ?" + std::to_string(i + 2);
  }
  m.db.exec(ddl + ")");
  SqliteStatement contents = m.db.prepare(
      "INSERT INTO gpkg_contents(table_name, data_type, identifier, description, srs_id) VALUES (?1, 'features', ?1, ?2, ?3)");
  contents.bind(1, name).bind(2, description).bind(3, srs_id).run();
  SqliteStatement geom = m.db.prepare(
      "INSERT INTO gpkg_geometry_columns(table_name, column_name, geometry_type_name, srs_id, z, m) "
      "VALUES (?1, 'geom', ?2, ?3, 0, 0)");
  geom.bind(1, name).bind(2, geometry == GpkgGeometry::Point ? "POINT" : "POLYGON").bind(3, srs_id).run();
  m.layer = name;
  m.geometry = geometry;
  m.srs_id = srs_id;
  m.columns = columns.size();
  m.any = false;
  m.insert = std::make_unique<SqliteStatement>(m.db, "INSERT INTO " + sql_identifier(name) + " (" + cols + ") VALUES (" + params + ")");
}

void GpkgWriter::add_feature(const Polygon& geometry, const std::vector<GpkgValue>& values) {
  Impl& m = *impl_;
  if (m.layer.empty()) throw std::logic_error("GpkgWriter::add_feature before begin_layer");
  if (values.size() != m.columns) throw std::logic_error("GpkgWriter::add_feature: one value per column");
  if (m.geometry == GpkgGeometry::Point ? geometry.size() != 1 : geometry.size() < 3)
    throw std::invalid_argument("a point feature has one vertex, a polygon at least 3");
  if (!std::all_of(geometry.begin(), geometry.end(), finite_point))
    throw std::invalid_argument("a feature of layer '" + m.layer + "' has a coordinate that is not a finite number");
  for (const Point2& p : geometry) {
    if (!m.any) {
      m.min_x = m.max_x = p.x;
      m.min_y = m.max_y = p.y;
      m.any = true;
    }
    m.min_x = std::min(m.min_x, p.x);
    m.max_x = std::max(m.max_x, p.x);
    m.min_y = std::min(m.min_y, p.y);
    m.max_y = std::max(m.max_y, p.y);
  }
  SqliteStatement& st = *m.insert;
  st.bind_blob(1, m.geometry == GpkgGeometry::Point ? gpkg_point_blob(m.srs_id, geometry[0])
                                                     : gpkg_polygon_blob(m.srs_id, geometry));
  for (std::size_t i = 0; i < values.size(); ++i) {
    const int index = static_cast<int>(i) + 2;
    std::visit(
        [&](const auto& v) {
          using T = std::decay_t<decltype(v)>;
          if constexpr (std::is_same_v<T, std::monostate>) {
            st.bind_null(index);
          } else {
            st.bind(index, v);
          }
        },
        values[i]);
  }
  st.run();
}

void GpkgWriter::finish() {
  impl_->end_layer();
  impl_->tx->commit();
  impl_->tx.reset();
  impl_->db.close();
}

}  // namespace lodestone
