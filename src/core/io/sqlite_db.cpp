// The SQLite RAII wrappers: error-code mapping to IoError kinds, NaN<->NULL, and close-on-destroy
// so an exception thrown mid-load never leaks a connection or statement.
#include "io/sqlite_db.h"

#include <sqlite3.h>

#include <cmath>
#include <limits>
#include <utility>

#include "io/file_access.h"

namespace lodestone {

// ---- SqliteDb ----

SqliteDb::SqliteDb(const std::filesystem::path& path, Mode mode) : label_(display_path(path)) {
  const int flags = mode == Mode::ReadOnly ? SQLITE_OPEN_READONLY
                                           : SQLITE_OPEN_READWRITE | (mode == Mode::Create ? SQLITE_OPEN_CREATE : 0);
  const std::string name = display_path(path);
  const int rc = sqlite3_open_v2(name.c_str(), &db_, flags, nullptr);
  if (rc != SQLITE_OK) {
    std::string msg = db_ ? sqlite3_errmsg(db_) : sqlite3_errstr(rc);
    sqlite3_close_v2(db_);
    db_ = nullptr;
    const IoError::Kind kind = mode != Mode::Create && rc == SQLITE_CANTOPEN ? IoError::Kind::NotFound
                                                                                 : IoError::Kind::Write;
    throw IoError(kind, label_ + ": cannot open (" + msg + ")");
  }
  sqlite3_extended_result_codes(db_, 1);
  // Another Lodestone instance may hold the file briefly; wait a little instead of failing at once.
  sqlite3_busy_timeout(db_, 2000);
}

SqliteDb::SqliteDb(SqliteDb&& other) noexcept
    : db_(std::exchange(other.db_, nullptr)), label_(std::move(other.label_)) {}

SqliteDb& SqliteDb::operator=(SqliteDb&& other) noexcept {
  if (this != &other) {
    close();
    db_ = std::exchange(other.db_, nullptr);
    label_ = std::move(other.label_);
  }
  return *this;
}

SqliteDb::~SqliteDb() { close(); }

void SqliteDb::close() {
  // close_v2 defers the close until outstanding statements are finalized, so it never fails hard.
  if (db_) sqlite3_close_v2(db_);
  db_ = nullptr;
}

void SqliteDb::fail(std::string_view action, IoError::Kind fallback) const {
  const int code = db_ ? sqlite3_extended_errcode(db_) : SQLITE_MISUSE;
  const std::string msg = db_ ? sqlite3_errmsg(db_) : "the file is closed";
  IoError::Kind kind = fallback;
  switch (code & 0xff) {
    // NOTADB too: ProjectFile checks the SQLite header before opening, so a file SQLite still
    // rejects has the right magic bytes and damaged content.
    case SQLITE_CORRUPT:
    case SQLITE_NOTADB: kind = IoError::Kind::Corrupt; break;
    case SQLITE_BUSY:
    case SQLITE_LOCKED:
    case SQLITE_READONLY:
    case SQLITE_FULL:
    case SQLITE_PERM: kind = IoError::Kind::Write; break;
    case SQLITE_IOERR:
      // A short read means the file ends before SQLite expects it to: it was cut off.
      kind = code == SQLITE_IOERR_SHORT_READ ? IoError::Kind::Corrupt : fallback;
      break;
    default: break;
  }
  std::string text = label_ + ": " + std::string(action) + ": " + msg;
  if ((code & 0xff) == SQLITE_BUSY || (code & 0xff) == SQLITE_LOCKED)
    text += " (is the project open in another Lodestone window?)";
  throw IoError(kind, text);
}

void SqliteDb::exec(std::string_view sql) {
  const std::string s(sql);
  char* err = nullptr;
  if (sqlite3_exec(db_, s.c_str(), nullptr, nullptr, &err) != SQLITE_OK) {
    sqlite3_free(err);
    fail("database command failed", IoError::Kind::Write);
  }
}

void SqliteDb::exec_quietly(const char* sql) noexcept {
  if (db_) sqlite3_exec(db_, sql, nullptr, nullptr, nullptr);
}

std::int64_t SqliteDb::last_insert_rowid() const { return sqlite3_last_insert_rowid(db_); }
int SqliteDb::changes() const { return sqlite3_changes(db_); }

bool SqliteDb::table_exists(std::string_view name) {
  SqliteStatement st(*this, "SELECT 1 FROM sqlite_master WHERE type = 'table' AND name = ?1");
  st.bind(1, name);
  return st.step();
}

// ---- SqliteStatement ----

SqliteStatement::SqliteStatement(SqliteDb& db, std::string_view sql) : db_(&db) {
  if (!db.handle()) db.fail("internal error", IoError::Kind::Write);
  if (sqlite3_prepare_v2(db.handle(), sql.data(), static_cast<int>(sql.size()), &stmt_, nullptr) != SQLITE_OK) {
    stmt_ = nullptr;
    db.fail("cannot read the database structure", IoError::Kind::Corrupt);
  }
}

SqliteStatement::SqliteStatement(SqliteStatement&& other) noexcept
    : db_(other.db_), stmt_(std::exchange(other.stmt_, nullptr)) {}

SqliteStatement::~SqliteStatement() {
  if (stmt_) sqlite3_finalize(stmt_);
}

SqliteStatement& SqliteStatement::bind(int index, double v) {
  // SQLite would turn NaN into NULL anyway; doing it explicitly documents the file format.
  const int rc = std::isnan(v) ? sqlite3_bind_null(stmt_, index) : sqlite3_bind_double(stmt_, index, v);
  if (rc != SQLITE_OK) db_->fail("cannot bind a value", IoError::Kind::Write);
  return *this;
}

SqliteStatement& SqliteStatement::bind(int index, std::int64_t v) {
  if (sqlite3_bind_int64(stmt_, index, v) != SQLITE_OK) db_->fail("cannot bind a value", IoError::Kind::Write);
  return *this;
}

SqliteStatement& SqliteStatement::bind(int index, std::string_view text) {
  if (sqlite3_bind_text64(stmt_, index, text.data(), text.size(), SQLITE_TRANSIENT, SQLITE_UTF8) != SQLITE_OK)
    db_->fail("cannot bind a value", IoError::Kind::Write);
  return *this;
}

SqliteStatement& SqliteStatement::bind_blob(int index, const std::vector<std::uint8_t>& bytes) {
  const int rc = bytes.empty() ? sqlite3_bind_zeroblob(stmt_, index, 0)
                               : sqlite3_bind_blob64(stmt_, index, bytes.data(), bytes.size(), SQLITE_TRANSIENT);
  if (rc != SQLITE_OK) db_->fail("cannot bind a value", IoError::Kind::Write);
  return *this;
}

SqliteStatement& SqliteStatement::bind_null(int index) {
  if (sqlite3_bind_null(stmt_, index) != SQLITE_OK) db_->fail("cannot bind a value", IoError::Kind::Write);
  return *this;
}

bool SqliteStatement::step() {
  const int rc = sqlite3_step(stmt_);
  if (rc == SQLITE_ROW) return true;
  if (rc == SQLITE_DONE) return false;
  const bool read_only = sqlite3_stmt_readonly(stmt_) != 0;
  sqlite3_reset(stmt_);
  db_->fail(read_only ? "cannot read" : "cannot write", read_only ? IoError::Kind::Corrupt : IoError::Kind::Write);
}

void SqliteStatement::reset() { sqlite3_reset(stmt_); }

bool SqliteStatement::is_null(int col) const { return sqlite3_column_type(stmt_, col) == SQLITE_NULL; }

double SqliteStatement::column_double(int col) const {
  if (is_null(col)) return std::numeric_limits<double>::quiet_NaN();
  return sqlite3_column_double(stmt_, col);
}

std::int64_t SqliteStatement::column_int64(int col) const { return sqlite3_column_int64(stmt_, col); }

std::string SqliteStatement::column_text(int col) const {
  const unsigned char* p = sqlite3_column_text(stmt_, col);
  if (!p) return {};
  return std::string(reinterpret_cast<const char*>(p), static_cast<std::size_t>(sqlite3_column_bytes(stmt_, col)));
}

const std::uint8_t* SqliteStatement::blob_data(int col) const {
  return static_cast<const std::uint8_t*>(sqlite3_column_blob(stmt_, col));
}

std::size_t SqliteStatement::blob_size(int col) const {
  return static_cast<std::size_t>(sqlite3_column_bytes(stmt_, col));
}

std::vector<std::uint8_t> SqliteStatement::column_blob(int col) const {
  const std::uint8_t* p = blob_data(col);  // must come before bytes(), per the SQLite docs
  const std::size_t n = blob_size(col);
  if (!p || n == 0) return {};
  return std::vector<std::uint8_t>(p, p + n);
}

// ---- SqliteTransaction ----

SqliteTransaction::SqliteTransaction(SqliteDb& db) : db_(db) { db_.exec("BEGIN IMMEDIATE"); }

SqliteTransaction::~SqliteTransaction() {
  if (open_) db_.exec_quietly("ROLLBACK");
}

void SqliteTransaction::commit() {
  db_.exec("COMMIT");
  open_ = false;
}

}  // namespace lodestone
