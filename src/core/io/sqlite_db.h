// RAII wrappers over the SQLite C API used by the project file: a connection, prepared statements
// and a transaction guard. Every SQLite failure becomes an IoError naming the file.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "io/io_error.h"

struct sqlite3;
struct sqlite3_stmt;

namespace lodestone {

class SqliteDb;

// A prepared statement; bind indices are 1-based, column indices 0-based (as in SQLite).
class SqliteStatement {
 public:
  SqliteStatement(SqliteDb& db, std::string_view sql);
  SqliteStatement(SqliteStatement&& other) noexcept;
  SqliteStatement& operator=(SqliteStatement&&) = delete;
  SqliteStatement(const SqliteStatement&) = delete;
  SqliteStatement& operator=(const SqliteStatement&) = delete;
  ~SqliteStatement();

  SqliteStatement& bind(int index, double v);          // NaN is bound as NULL
  SqliteStatement& bind(int index, std::int64_t v);
  SqliteStatement& bind(int index, int v) { return bind(index, static_cast<std::int64_t>(v)); }
  SqliteStatement& bind(int index, std::string_view text);
  SqliteStatement& bind(int index, const std::string& text) { return bind(index, std::string_view(text)); }
  SqliteStatement& bind(int index, const char* text) { return bind(index, std::string_view(text)); }
  SqliteStatement& bind_blob(int index, const std::vector<std::uint8_t>& bytes);  // empty -> zero-length blob
  SqliteStatement& bind_null(int index);

  // Runs one step: true when a row is available, false when done.
  bool step();
  // step() for statements that return no rows.
  void run() { step(); reset(); }
  void reset();  // ready to run again (bindings are kept)

  bool is_null(int col) const;
  double column_double(int col) const;                 // NULL -> NaN
  std::int64_t column_int64(int col) const;            // NULL -> 0
  std::string column_text(int col) const;              // NULL -> ""
  std::vector<std::uint8_t> column_blob(int col) const;
  // Raw view of a blob column, valid until the next step/reset.
  const std::uint8_t* blob_data(int col) const;
  std::size_t blob_size(int col) const;

 private:
  SqliteDb* db_;
  sqlite3_stmt* stmt_ = nullptr;
};

class SqliteDb {
 public:
  // ReadOnly: an existing file, never written (a reader beside the process that holds the project;
  // SQLite's WAL lets it read a consistent snapshot while the writer commits).
  enum class Mode { OpenExisting, Create, ReadOnly };
  // Throws IoError (NotFound for a missing file with OpenExisting or ReadOnly, else Corrupt/Write).
  SqliteDb(const std::filesystem::path& path, Mode mode);
  SqliteDb(SqliteDb&& other) noexcept;
  SqliteDb& operator=(SqliteDb&& other) noexcept;
  SqliteDb(const SqliteDb&) = delete;
  SqliteDb& operator=(const SqliteDb&) = delete;
  ~SqliteDb();

  void exec(std::string_view sql);  // one or more statements, no results
  // exec() that ignores failure, for ROLLBACK in cleanup paths (must not mask the first error).
  void exec_quietly(const char* sql) noexcept;
  SqliteStatement prepare(std::string_view sql) { return SqliteStatement(*this, sql); }
  std::int64_t last_insert_rowid() const;
  int changes() const;
  bool table_exists(std::string_view name);
  void close();  // explicit close (the destructor also closes); further use is an error

  const std::string& label() const { return label_; }
  sqlite3* handle() const { return db_; }
  // Throws IoError "<file>: <action>: <sqlite message>". SQLite's corruption and "not a database"
  // codes map to Corrupt, busy/locked/read-only/full to Write, the rest to `fallback`.
  [[noreturn]] void fail(std::string_view action, IoError::Kind fallback) const;

 private:
  sqlite3* db_ = nullptr;
  std::string label_;  // the file name, for messages
};

// BEGIN IMMEDIATE on construction (so a writer never deadlocks halfway), ROLLBACK on destruction
// unless commit() was called: an exception anywhere in a write leaves the file unchanged.
class SqliteTransaction {
 public:
  explicit SqliteTransaction(SqliteDb& db);
  SqliteTransaction(const SqliteTransaction&) = delete;
  SqliteTransaction& operator=(const SqliteTransaction&) = delete;
  ~SqliteTransaction();
  void commit();

 private:
  SqliteDb& db_;
  bool open_ = true;
};

}  // namespace lodestone
