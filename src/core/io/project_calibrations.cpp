// calibration_details: the table, and its writes and reads (see project_calibrations.h for why a
// side table rather than new columns in calibrations).
#include "io/project_calibrations.h"

#include <unordered_map>

namespace lodestone {

namespace {

constexpr const char* kDetailsSql = R"sql(
CREATE TABLE IF NOT EXISTS calibration_details (
  calibration_id  INTEGER PRIMARY KEY REFERENCES calibrations(id) ON DELETE CASCADE,
  model_key       TEXT NOT NULL DEFAULT '',
  model_reason    TEXT NOT NULL DEFAULT '',
  gaps_pct        REAL,
  variance_pct    REAL,
  wobble_pct      REAL,
  residual_rms_ut REAL,
  accepted        INTEGER NOT NULL DEFAULT 0,
  offset_known_x  INTEGER NOT NULL DEFAULT 1,
  offset_known_y  INTEGER NOT NULL DEFAULT 1,
  offset_known_z  INTEGER NOT NULL DEFAULT 1,
  soft_iron_heading_only INTEGER NOT NULL DEFAULT 0
);
)sql";

std::int64_t flag(bool b) { return b ? 1 : 0; }

}  // namespace

void ensure_calibration_details_table(SqliteDb& db) { db.exec(kDetailsSql); }

void write_calibration_details(SqliteDb& db, std::int64_t calibration_id, const CalibrationRecord& r) {
  ensure_calibration_details_table(db);
  SqliteStatement st = db.prepare(
      "INSERT OR REPLACE INTO calibration_details(calibration_id, model_key, model_reason, gaps_pct, variance_pct, "
      "wobble_pct, residual_rms_ut, accepted, offset_known_x, offset_known_y, offset_known_z, "
      "soft_iron_heading_only) VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?11, ?12)");
  st.bind(1, calibration_id)
      .bind(2, r.model_key)
      .bind(3, r.model_reason)
      .bind(4, r.gaps_pct)
      .bind(5, r.variance_pct)
      .bind(6, r.wobble_pct)
      .bind(7, r.residual_rms_ut)
      .bind(8, flag(r.accepted))
      .bind(9, flag(r.offset_known[0]))
      .bind(10, flag(r.offset_known[1]))
      .bind(11, flag(r.offset_known[2]))
      .bind(12, flag(r.soft_iron_heading_only))
      .run();
}

void read_calibration_details(SqliteDb& db, Project& project) {
  if (project.calibrations.empty() || !db.table_exists("calibration_details")) return;
  std::unordered_map<std::int64_t, CalibrationRecord*> by_id;
  for (CalibrationRecord& c : project.calibrations) by_id[c.id] = &c;
  SqliteStatement st = db.prepare(
      "SELECT calibration_id, model_key, model_reason, gaps_pct, variance_pct, wobble_pct, residual_rms_ut, "
      "accepted, offset_known_x, offset_known_y, offset_known_z, soft_iron_heading_only FROM calibration_details");
  while (st.step()) {
    const auto it = by_id.find(st.column_int64(0));
    if (it == by_id.end()) continue;  // a row whose calibration is gone (written without foreign keys)
    CalibrationRecord& c = *it->second;
    c.model_key = st.column_text(1);
    c.model_reason = st.column_text(2);
    c.gaps_pct = st.column_double(3);
    c.variance_pct = st.column_double(4);
    c.wobble_pct = st.column_double(5);
    c.residual_rms_ut = st.column_double(6);
    c.accepted = st.column_int64(7) != 0;
    for (int k = 0; k < 3; ++k) c.offset_known[static_cast<std::size_t>(k)] = st.column_int64(8 + k) != 0;
    c.soft_iron_heading_only = st.column_int64(11) != 0;
  }
}

}  // namespace lodestone
