// The *.lodestone file format, schema version 2: table definitions, the checks that decide
// whether a file on disk is a Lodestone project this build can read, and the upgrade of older files.
//
// Versions: 1 = the first format; 2 = sites.plan_rotation_deg (the surveyor's axis direction).
// The meta row min_reader_version names the oldest schema that reads the file correctly: 1 while
// every plan is unrotated (a schema-1 build then sees exactly what this one sees), 2 as soon as one
// site has a rotated axis (a schema-1 build would draw its plan and re-frame its points without
// the rotation, so it refuses the file with its "newer Lodestone" message instead).
#pragma once

#include <filesystem>

#include "io/sqlite_db.h"

namespace lodestone {

inline constexpr int kProjectSchemaVersion = 2;
// SQLite PRAGMA application_id ("LDST"): lets `file` and other tools recognise the format.
inline constexpr int kProjectApplicationId = 0x4C445354;

// Creates every table and writes the meta rows (application "lodestone", schema_version 2,
// min_reader_version 1).
void create_project_schema(SqliteDb& db);

// After check_project_meta() accepted the file: upgrades an older schema in place (one
// transaction; schema 1 gets the plan_rotation_deg column, every plan rotation 0). A file that
// already has everything is not written.
void upgrade_project_schema(SqliteDb& db);

// True when upgrade_project_schema() would write (an older schema): a read-only reader refuses
// such a file rather than misread it.
bool project_schema_needs_upgrade(SqliteDb& db);

// Sets min_reader_version from the content (see above). Call inside the transaction that wrote
// a site row.
void update_min_reader_version(SqliteDb& db);

// Before SQLite touches the file: exists, is a regular file, starts with the SQLite header and is
// not shorter than the header says (a cut-off copy). Throws NotFound / NotLodestone / Corrupt.
void check_project_file_header(const std::filesystem::path& path);

// After opening: the meta table says application "lodestone" and a schema this build reads.
// Throws NotLodestone or NewerVersion (or Corrupt for an unreadable meta table).
void check_project_meta(SqliteDb& db);

}  // namespace lodestone
