// Schema version 2 of the project file, the format checks run when a file is opened and the
// upgrade of schema-1 files.
// Layout notes: a site's rooms and obstacles are small JSON point lists (readable with the sqlite3
// shell); sample streams and per-sample poses are BLOBs (io/sample_blob.h) because walks hold tens
// of thousands of samples; NULL stands for NaN in every REAL column.
#include "io/project_schema.h"

#include <algorithm>
#include <charconv>
#include <cstdint>
#include <fstream>
#include <optional>
#include <string>

#include "io/file_access.h"
#include "io/project_calibrations.h"

namespace lodestone {

namespace {

constexpr const char* kSchemaSql = R"sql(
CREATE TABLE meta (
  key   TEXT PRIMARY KEY,
  value TEXT NOT NULL
);
CREATE TABLE sites (
  id               INTEGER PRIMARY KEY,
  seq              INTEGER NOT NULL,
  name             TEXT NOT NULL UNIQUE,
  plan_image_path  TEXT NOT NULL DEFAULT '',
  plan_image       BLOB,
  width_px         INTEGER NOT NULL DEFAULT 0,
  height_px        INTEGER NOT NULL DEFAULT 0,
  metres_per_pixel REAL NOT NULL DEFAULT 0,
  origin_u_px      REAL NOT NULL DEFAULT 0,
  origin_v_px      REAL NOT NULL DEFAULT 0,
  plan_rotation_deg REAL NOT NULL DEFAULT 0,  -- schema 2: site +x axis, degrees CCW from image right
  geo_lat_deg      REAL,            -- the three geo columns are NULL together: no geo-reference
  geo_lon_deg      REAL,
  geo_rotation_deg REAL,
  grid_cell_m      REAL NOT NULL DEFAULT 1,
  grid_origin_x    REAL NOT NULL DEFAULT 0,
  grid_origin_y    REAL NOT NULL DEFAULT 0
);
CREATE TABLE rooms (
  site_id INTEGER NOT NULL REFERENCES sites(id) ON DELETE CASCADE,
  seq     INTEGER NOT NULL,
  name    TEXT NOT NULL,
  outline TEXT NOT NULL            -- JSON [[x,y],...] in site metres
);
CREATE TABLE obstacles (
  site_id INTEGER NOT NULL REFERENCES sites(id) ON DELETE CASCADE,
  seq     INTEGER NOT NULL,
  outline TEXT NOT NULL
);
CREATE TABLE fingerprints (
  id           INTEGER PRIMARY KEY AUTOINCREMENT,   -- never reused, so stale ids cannot alias
  site_id      INTEGER NOT NULL REFERENCES sites(id) ON DELETE CASCADE,
  seq          INTEGER NOT NULL,
  x REAL, y REAL,
  room         TEXT NOT NULL DEFAULT '',
  mean_xs REAL, mean_ys REAL, mean_zs REAL, mean_f REAL, mean_hs REAL, mean_v REAL, mean_h REAL,
  sd_xs REAL, sd_ys REAL, sd_zs REAL, sd_f REAL, sd_hs REAL, sd_v REAL, sd_h REAL,
  sample_count INTEGER NOT NULL DEFAULT 0,
  timestamp    REAL,
  sensor_id    TEXT NOT NULL DEFAULT '',
  note         TEXT NOT NULL DEFAULT ''
);
CREATE TABLE fingerprint_samples (
  fingerprint_id INTEGER PRIMARY KEY REFERENCES fingerprints(id) ON DELETE CASCADE,
  sample_count   INTEGER NOT NULL,
  data           BLOB NOT NULL     -- sample stream, io/sample_blob.h
);
CREATE TABLE walks (
  id           INTEGER PRIMARY KEY AUTOINCREMENT,
  site_id      INTEGER NOT NULL REFERENCES sites(id) ON DELETE CASCADE,
  seq          INTEGER NOT NULL,
  name         TEXT NOT NULL DEFAULT '',
  sensor_id    TEXT NOT NULL DEFAULT '',
  sample_count INTEGER NOT NULL,
  samples      BLOB NOT NULL,     -- sample stream
  poses        BLOB               -- point list, one per sample, or NULL
);
CREATE TABLE waypoints (
  walk_id INTEGER NOT NULL REFERENCES walks(id) ON DELETE CASCADE,
  seq     INTEGER NOT NULL,
  t REAL, x REAL, y REAL
);
CREATE TABLE walk_rooms (         -- per-sample room names, run-length encoded
  walk_id      INTEGER NOT NULL REFERENCES walks(id) ON DELETE CASCADE,
  first_sample INTEGER NOT NULL,
  count        INTEGER NOT NULL,
  room         TEXT NOT NULL
);
CREATE TABLE calibrations (
  id        INTEGER PRIMARY KEY AUTOINCREMENT,
  seq       INTEGER NOT NULL,
  sensor_id TEXT NOT NULL DEFAULT '',
  model     TEXT NOT NULL DEFAULT 'hard-iron',
  offset_x REAL, offset_y REAL, offset_z REAL,
  m00 REAL, m01 REAL, m02 REAL, m10 REAL, m11 REAL, m12 REAL, m20 REAL, m21 REAL, m22 REAL,
  field_strength_ut REAL,
  fit_error_pct     REAL,
  date              REAL,
  sample_count      INTEGER NOT NULL DEFAULT 0
);
CREATE INDEX rooms_site ON rooms(site_id, seq);
CREATE INDEX obstacles_site ON obstacles(site_id, seq);
CREATE INDEX fingerprints_site ON fingerprints(site_id, seq);
CREATE INDEX walks_site ON walks(site_id, seq);
CREATE INDEX waypoints_walk ON waypoints(walk_id, seq);
CREATE INDEX walk_rooms_walk ON walk_rooms(walk_id, first_sample);
)sql";

// The oldest schema that reads a file without rotated plans exactly as this build does.
constexpr int kOldestReaderVersion = 1;

bool has_column(SqliteDb& db, const char* table, const char* column) {
  SqliteStatement st = db.prepare(std::string("SELECT 1 FROM pragma_table_info('") + table + "') WHERE name = ?1");
  st.bind(1, column);
  return st.step();
}

std::uint32_t be32(const unsigned char* p) {
  return (std::uint32_t{p[0]} << 24) | (std::uint32_t{p[1]} << 16) | (std::uint32_t{p[2]} << 8) | std::uint32_t{p[3]};
}

}  // namespace

void create_project_schema(SqliteDb& db) {
  db.exec("PRAGMA application_id = " + std::to_string(kProjectApplicationId) +
          "; PRAGMA user_version = " + std::to_string(kProjectSchemaVersion) + ";");
  SqliteTransaction tx(db);
  db.exec(kSchemaSql);
  ensure_calibration_details_table(db);
  SqliteStatement put = db.prepare("INSERT INTO meta(key, value) VALUES (?1, ?2)");
  put.bind(1, "application").bind(2, "lodestone").run();
  put.bind(1, "schema_version").bind(2, std::to_string(kProjectSchemaVersion)).run();
  // Readable by schema-1 builds until a plan is rotated (update_min_reader_version).
  put.bind(1, "min_reader_version").bind(2, std::to_string(kOldestReaderVersion)).run();
  put.bind(1, "project_name").bind(2, "").run();
  tx.commit();
}

void check_project_file_header(const std::filesystem::path& path) {
  namespace fs = std::filesystem;
  const std::string name = display_path(path);
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (!fs::exists(st)) throw IoError(IoError::Kind::NotFound, name + ": no such file");
  if (!fs::is_regular_file(st)) throw IoError(IoError::Kind::NotFound, name + ": is not a file");
  const std::uintmax_t size = fs::file_size(path, ec);
  if (ec) throw IoError(IoError::Kind::NotFound, name + ": cannot be read (" + ec.message() + ")");
  if (size == 0) {
    throw IoError(IoError::Kind::Corrupt,
                  name + ": the file is empty (0 bytes); it is not a Lodestone project or it was cut off");
  }
  unsigned char header[100] = {};
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoError(IoError::Kind::NotFound, name + ": cannot be read");
  in.read(reinterpret_cast<char*>(header), sizeof header);
  const auto got = static_cast<std::size_t>(in.gcount());
  static constexpr char kMagic[] = "SQLite format 3";  // 16 bytes including the terminating NUL
  const bool magic_ok = got >= 16 && std::equal(kMagic, kMagic + 16, reinterpret_cast<const char*>(header));
  if (!magic_ok) {
    throw IoError(IoError::Kind::NotLodestone,
                  name + ": is not a Lodestone project (it is not an SQLite database)");
  }
  if (got < sizeof header) throw IoError(IoError::Kind::Corrupt, name + ": the file is cut off (header incomplete)");
  // Page size at offset 16 (1 means 65536); page count at 28, trusted only when the
  // "version-valid-for" number at 92 equals the change counter at 24 (SQLite file format, 1.3).
  std::uint32_t page_size = (std::uint32_t{header[16]} << 8) | header[17];
  if (page_size == 1) page_size = 65536;
  const std::uint32_t pages = be32(header + 28);
  const bool count_valid = pages != 0 && be32(header + 92) == be32(header + 24);
  if (page_size < 512 || (page_size & (page_size - 1)) != 0)
    throw IoError(IoError::Kind::Corrupt, name + ": the file is damaged (bad page size in the header)");
  if (count_valid && size < std::uintmax_t{page_size} * pages) {
    throw IoError(IoError::Kind::Corrupt,
                  name + ": the file is cut off (" + std::to_string(size) + " of " +
                      std::to_string(std::uintmax_t{page_size} * pages) + " bytes); restore it from a backup");
  }
}

void check_project_meta(SqliteDb& db) {
  const std::string& name = db.label();
  if (!db.table_exists("meta")) {
    throw IoError(IoError::Kind::NotLodestone,
                  name + ": is an SQLite database but not a Lodestone project (no meta table)");
  }
  std::string application, version_text, min_reader_text;
  std::optional<SqliteStatement> query;
  try {
    query.emplace(db, "SELECT key, value FROM meta");
  } catch (const IoError& e) {
    if (e.kind() != IoError::Kind::Corrupt) throw;
    // Some other program's "meta" table (no key/value columns).
    throw IoError(IoError::Kind::NotLodestone,
                  name + ": is an SQLite database but not a Lodestone project (unexpected meta table)");
  }
  SqliteStatement& st = *query;
  while (st.step()) {
    const std::string key = st.column_text(0);
    if (key == "application") application = st.column_text(1);
    else if (key == "schema_version") version_text = st.column_text(1);
    else if (key == "min_reader_version") min_reader_text = st.column_text(1);
  }
  if (application != "lodestone") {
    throw IoError(IoError::Kind::NotLodestone,
                  name + ": is an SQLite database but not a Lodestone project (application '" + application + "')");
  }
  const auto parse = [](const std::string& s, int& out) {
    const auto res = std::from_chars(s.data(), s.data() + s.size(), out);
    return !s.empty() && res.ec == std::errc() && res.ptr == s.data() + s.size();
  };
  int version = 0;
  if (!parse(version_text, version) || version < 1)
    throw IoError(IoError::Kind::Corrupt, name + ": the file is damaged (bad schema version '" + version_text + "')");
  int min_reader = version;
  if (!min_reader_text.empty() && !parse(min_reader_text, min_reader)) min_reader = version;
  if (version > kProjectSchemaVersion && min_reader > kProjectSchemaVersion) {
    throw IoError(IoError::Kind::NewerVersion,
                  name + ": was written by a newer Lodestone (file schema " + std::to_string(version) +
                      ", this version reads schema " + std::to_string(kProjectSchemaVersion) +
                      "); update Lodestone to open it");
  }
}

bool project_schema_needs_upgrade(SqliteDb& db) { return !has_column(db, "sites", "plan_rotation_deg"); }

void upgrade_project_schema(SqliteDb& db) {
  if (!project_schema_needs_upgrade(db)) return;  // schema 2 or a newer one that has it
  SqliteTransaction tx(db);
  db.exec("ALTER TABLE sites ADD COLUMN plan_rotation_deg REAL NOT NULL DEFAULT 0");
  // Only ever raised: a newer file readable by this build keeps its own number.
  SqliteStatement st = db.prepare(
      "UPDATE meta SET value = ?1 WHERE key = 'schema_version' AND CAST(value AS INTEGER) < ?2");
  st.bind(1, std::to_string(kProjectSchemaVersion)).bind(2, kProjectSchemaVersion).run();
  db.exec("INSERT OR IGNORE INTO meta(key, value) VALUES ('min_reader_version', '1')");
  tx.commit();
}

void update_min_reader_version(SqliteDb& db) {
  SqliteStatement rotated = db.prepare("SELECT EXISTS (SELECT 1 FROM sites WHERE plan_rotation_deg <> 0)");
  rotated.step();
  const int needed = rotated.column_int64(0) != 0 ? kProjectSchemaVersion : kOldestReaderVersion;
  // In a file of this schema the value is exactly what the content needs; a newer schema may have
  // raised it for reasons of its own, so there it is only ever raised.
  SqliteStatement st = db.prepare(
      "UPDATE meta SET value = ?1 WHERE key = 'min_reader_version' AND ("
      "(SELECT CAST(value AS INTEGER) FROM meta WHERE key = 'schema_version') <= ?2 "
      "OR CAST(value AS INTEGER) < ?3)");
  st.bind(1, std::to_string(needed)).bind(2, kProjectSchemaVersion).bind(3, needed).run();
}

}  // namespace lodestone
