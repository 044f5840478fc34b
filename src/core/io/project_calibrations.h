// The calibration details of the project file: model key and reason, coverage metrics, acceptance,
// which offset components are known and the heading-only soft-iron flag of each calibration row.
#pragma once

#include <cstdint>

#include "io/sqlite_db.h"
#include "survey/project.h"

namespace lodestone {

// They live in their own table, calibration_details (one row per calibrations row, deleted with
// it), added to schema 1 without changing the calibrations table: Lodestone builds that predate
// it still open and rewrite the file (they ignore the table), and files that predate it open here
// with the details missing (model_key "", NaN metrics).

// CREATE TABLE IF NOT EXISTS: new files get it at creation, older files on their first calibration
// write (inside that write's transaction, so a failed write leaves the file as it was).
void ensure_calibration_details_table(SqliteDb& db);

// Writes (replaces) the details of the calibration row `calibration_id`.
void write_calibration_details(SqliteDb& db, std::int64_t calibration_id, const CalibrationRecord& record);

// Fills the details of every calibration in `project` (matched by id) when the file has them.
void read_calibration_details(SqliteDb& db, Project& project);

}  // namespace lodestone
