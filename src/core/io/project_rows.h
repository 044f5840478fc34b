// How the in-memory project structs map to rows of the project file (schema in project_schema.cpp):
// row writers for each table and a whole-file reader. Used by ProjectFile inside its transactions.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "io/sqlite_db.h"
#include "survey/project.h"

namespace lodestone {

class ProjectRowWriter {
 public:
  explicit ProjectRowWriter(SqliteDb& db) : db_(db) {}

  std::optional<std::int64_t> find_site_id(const std::string& name);
  std::int64_t insert_site(const Site& site, std::int64_t seq);
  void update_site(std::int64_t site_id, const Site& site);  // row and shapes, not its data
  // id 0 lets SQLite choose; otherwise the row gets exactly that id.
  std::int64_t insert_fingerprint(std::int64_t site_id, std::int64_t seq, const Fingerprint& fp, std::int64_t id);
  bool update_fingerprint(const Fingerprint& fp);  // false when there is no row with fp.id
  std::int64_t insert_walk(std::int64_t site_id, std::int64_t seq, const Walk& walk, std::int64_t id);
  // Re-framing (io/project_positions.cpp): only the positions change, in place. False when the
  // row does not exist (or, for a walk, is not in site `site_id`).
  bool update_fingerprint_position(std::int64_t site_id, std::int64_t id, const Point2& position);
  bool update_walk_positions(std::int64_t site_id, const Walk& walk);
  // Insert or replace (by id when non-zero).
  std::int64_t put_calibration(std::int64_t seq, const CalibrationRecord& c, std::int64_t id);
  std::int64_t next_seq(const char* table, std::optional<std::int64_t> site_id);

 private:
  void write_shapes(std::int64_t site_id, const Site& site);
  void write_fingerprint_samples(std::int64_t fp_id, const Fingerprint& fp);
  SqliteStatement& stmt(std::optional<SqliteStatement>& slot, const char* sql);

  SqliteDb& db_;
  std::optional<SqliteStatement> fp_insert_, fp_samples_insert_, waypoint_insert_, room_run_insert_;
};

// The whole content of the file, in stored order (calibrations and the project name included).
Project read_project_rows(SqliteDb& db);

}  // namespace lodestone
