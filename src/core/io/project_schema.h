// The *.lodestone file format, schema version 1: table definitions, and the checks that decide
// whether a file on disk is a Lodestone project this build can read.
#pragma once

#include <filesystem>

#include "io/sqlite_db.h"

namespace lodestone {

inline constexpr int kProjectSchemaVersion = 1;
// SQLite PRAGMA application_id ("LDST"): lets `file` and other tools recognise the format.
inline constexpr int kProjectApplicationId = 0x4C445354;

// Creates every table and writes the meta rows (application "lodestone", schema_version 1).
void create_project_schema(SqliteDb& db);

// Before SQLite touches the file: exists, is a regular file, starts with the SQLite header and is
// not shorter than the header says (a cut-off copy). Throws NotFound / NotLodestone / Corrupt.
void check_project_file_header(const std::filesystem::path& path);

// After opening: the meta table says application "lodestone" and a schema this build reads.
// Throws NotLodestone or NewerVersion (or Corrupt for an unreadable meta table).
void check_project_meta(SqliteDb& db);

}  // namespace lodestone
