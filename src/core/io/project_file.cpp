// ProjectFile: opening/creating with format checks, whole-project save, and the small per-record
// transactions the survey screens use (one fingerprint per recorded cell).
#include "io/project_file.h"

#include <set>
#include <system_error>
#include <utility>

#include "io/file_access.h"
#include "io/project_calibrations.h"
#include "io/project_gp_cache.h"
#include "io/project_lock.h"
#include "io/project_rows.h"
#include "io/project_schema.h"
#include "io/sqlite_db.h"

namespace lodestone {

namespace fs = std::filesystem;

struct ProjectFile::Impl {
  fs::path path;
  ProjectLock lock;  // declared before db: the connection closes (and checkpoints) before unlocking
  SqliteDb db;
  Impl(fs::path p, ProjectLock l, SqliteDb d) : path(std::move(p)), lock(std::move(l)), db(std::move(d)) {}
  // Back to a rollback journal on close: this checkpoints the WAL into the file and removes it, and
  // leaves a plain single-file database that read-only media and other tools open without side
  // files. After a crash the file is still in WAL mode and the next open replays the log.
  // Never waits: with another connection of this process still open the switch is skipped.
  ~Impl() { db.exec_quietly("PRAGMA busy_timeout = 0; PRAGMA journal_mode = DELETE"); }
  Impl(const Impl&) = delete;
  Impl& operator=(const Impl&) = delete;
};

namespace {

// Foreign keys are per connection in SQLite: without this, deleting a site would orphan rows.
void enable_foreign_keys(SqliteDb& db) { db.exec("PRAGMA foreign_keys = ON;"); }

// WAL while open: a committed cell is one append to "<project>-wal" (no rewrite of the database
// per cell) and survives a crash of the process; the next open replays it. Only called after the
// format checks, because switching the journal mode writes the file header.
void enable_wal(SqliteDb& db) { db.exec("PRAGMA journal_mode = WAL; PRAGMA synchronous = FULL;"); }

void remove_with_journals(const fs::path& path) {
  std::error_code ec;
  for (const char* suffix : {"", "-journal", "-wal", "-shm"}) {
    fs::path p = path;
    p += suffix;
    fs::remove(p, ec);
  }
}

std::int64_t require_site(ProjectRowWriter& rows, const SqliteDb& db, const std::string& site_name) {
  const std::optional<std::int64_t> id = rows.find_site_id(site_name);
  if (!id) throw IoError(IoError::Kind::Write, db.label() + ": there is no site named '" + site_name + "'");
  return *id;
}

// Ids in `items` that are non-zero and appear once: those keep their id in save().
template <typename T>
std::set<std::int64_t> unique_ids(const std::vector<const T*>& items) {
  std::set<std::int64_t> seen, dup;
  for (const T* item : items)
    if (item->id > 0 && !seen.insert(item->id).second) dup.insert(item->id);
  for (std::int64_t d : dup) seen.erase(d);
  return seen;
}

}  // namespace

ProjectFile::ProjectFile(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
ProjectFile::ProjectFile(ProjectFile&&) noexcept = default;
ProjectFile& ProjectFile::operator=(ProjectFile&&) noexcept = default;
ProjectFile::~ProjectFile() = default;

const fs::path& ProjectFile::path() const { return impl_->path; }

ProjectFile ProjectFile::create(const fs::path& path, CreateMode mode) {
  std::error_code ec;
  if (fs::exists(path, ec)) {
    if (mode == CreateMode::FailIfExists)
      throw IoError(IoError::Kind::Write, display_path(path) + ": already exists");
    if (fs::is_directory(path, ec))
      throw IoError(IoError::Kind::Write, display_path(path) + ": is a folder");
  }
  ProjectLock lock = ProjectLock::acquire(path);
  if (mode == CreateMode::Overwrite) remove_with_journals(path);
  try {
    SqliteDb db(path, SqliteDb::Mode::Create);
    enable_foreign_keys(db);
    create_project_schema(db);
    enable_wal(db);
    return ProjectFile(std::make_unique<Impl>(path, std::move(lock), std::move(db)));
  } catch (...) {
    remove_with_journals(path);  // do not leave a half-initialised file behind
    throw;
  }
}

ProjectFile ProjectFile::open(const fs::path& path) {
  check_project_file_header(path);
  ProjectLock lock = ProjectLock::acquire(path);
  SqliteDb db(path, SqliteDb::Mode::OpenExisting);
  enable_foreign_keys(db);
  check_project_meta(db);  // a newer, foreign or damaged file is refused before anything is written
  enable_wal(db);
  upgrade_project_schema(db);
  return ProjectFile(std::make_unique<Impl>(path, std::move(lock), std::move(db)));
}

Project ProjectFile::load() const {
  // A read transaction gives one consistent snapshot even if another connection writes meanwhile.
  impl_->db.exec("BEGIN");
  try {
    Project p = read_project_rows(impl_->db);
    read_calibration_details(impl_->db, p);
    impl_->db.exec("COMMIT");
    return p;
  } catch (...) {
    impl_->db.exec_quietly("ROLLBACK");
    throw;
  }
}

void ProjectFile::save(const Project& project) {
  SqliteDb& db = impl_->db;
  {
    std::set<std::string> names;
    for (const SiteData& s : project.sites)
      if (!names.insert(s.site.name).second)
        throw IoError(IoError::Kind::Write, db.label() + ": two sites are named '" + s.site.name + "'");
  }
  SqliteTransaction tx(db);
  // Children first is not needed (foreign keys cascade), but explicit deletes are clearer and fast.
  db.exec("DELETE FROM walk_rooms; DELETE FROM waypoints; DELETE FROM walks; DELETE FROM fingerprint_samples; "
          "DELETE FROM fingerprints; DELETE FROM rooms; DELETE FROM obstacles; DELETE FROM sites; "
          "DELETE FROM calibrations;");
  ProjectRowWriter rows(db);
  {
    SqliteStatement st = db.prepare("UPDATE meta SET value = ?1 WHERE key = 'project_name'");
    st.bind(1, project.name).run();
  }

  std::vector<const Fingerprint*> all_fps;
  std::vector<const Walk*> all_walks;
  std::vector<const CalibrationRecord*> all_cals;
  for (const SiteData& s : project.sites) {
    for (const Fingerprint& f : s.fingerprints) all_fps.push_back(&f);
    for (const Walk& w : s.walks) all_walks.push_back(&w);
  }
  for (const CalibrationRecord& c : project.calibrations) all_cals.push_back(&c);
  const std::set<std::int64_t> keep_fp = unique_ids(all_fps), keep_walk = unique_ids(all_walks),
                               keep_cal = unique_ids(all_cals);

  // Two passes per table: rows keeping their id go first, so an auto-assigned id (max + 1) can
  // never collide with an explicit one inserted later. Order is kept by the seq column.
  std::vector<std::int64_t> site_ids;
  for (std::size_t i = 0; i < project.sites.size(); ++i)
    site_ids.push_back(rows.insert_site(project.sites[i].site, static_cast<std::int64_t>(i)));
  for (const bool explicit_pass : {true, false}) {
    for (std::size_t i = 0; i < project.sites.size(); ++i) {
      const SiteData& s = project.sites[i];
      for (std::size_t k = 0; k < s.fingerprints.size(); ++k) {
        const Fingerprint& f = s.fingerprints[k];
        if (keep_fp.count(f.id) != static_cast<std::size_t>(explicit_pass)) continue;
        rows.insert_fingerprint(site_ids[i], static_cast<std::int64_t>(k), f, explicit_pass ? f.id : 0);
      }
      for (std::size_t k = 0; k < s.walks.size(); ++k) {
        const Walk& w = s.walks[k];
        if (keep_walk.count(w.id) != static_cast<std::size_t>(explicit_pass)) continue;
        rows.insert_walk(site_ids[i], static_cast<std::int64_t>(k), w, explicit_pass ? w.id : 0);
      }
    }
    for (std::size_t k = 0; k < project.calibrations.size(); ++k) {
      const CalibrationRecord& c = project.calibrations[k];
      if (keep_cal.count(c.id) != static_cast<std::size_t>(explicit_pass)) continue;
      const std::int64_t cal_id = rows.put_calibration(static_cast<std::int64_t>(k), c, explicit_pass ? c.id : 0);
      write_calibration_details(db, cal_id, c);
    }
  }
  update_min_reader_version(db);  // also when the project has no sites left
  tx.commit();
}

void ProjectFile::add_site(const Site& site) {
  SqliteTransaction tx(impl_->db);
  ProjectRowWriter rows(impl_->db);
  rows.insert_site(site, rows.next_seq("sites", std::nullopt));
  tx.commit();
}

void ProjectFile::update_site(const Site& site) {
  SqliteTransaction tx(impl_->db);
  ProjectRowWriter rows(impl_->db);
  rows.update_site(require_site(rows, impl_->db, site.name), site);
  tx.commit();
}

void ProjectFile::delete_site(const std::string& site_name) {
  SqliteTransaction tx(impl_->db);
  ProjectRowWriter rows(impl_->db);
  SqliteStatement st = impl_->db.prepare("DELETE FROM sites WHERE id = ?1");
  st.bind(1, require_site(rows, impl_->db, site_name)).run();
  update_min_reader_version(impl_->db);
  tx.commit();
}

void ProjectFile::replace_site_frame(const SiteData& moved) {
  SqliteDb& db = impl_->db;
  SqliteTransaction tx(db);  // all or nothing: a failure or a crash half-way leaves the old frame
  ProjectRowWriter rows(db);
  const std::int64_t site_id = require_site(rows, db, moved.site.name);
  rows.update_site(site_id, moved.site);
  for (const Fingerprint& fp : moved.fingerprints)
    if (fp.id <= 0 || !rows.update_fingerprint_position(site_id, fp.id, fp.position))
      throw IoError(IoError::Kind::Write, db.label() + ": site '" + moved.site.name +
                                              "' has no fingerprint with id " + std::to_string(fp.id));
  for (const Walk& w : moved.walks)
    if (w.id <= 0 || !rows.update_walk_positions(site_id, w))
      throw IoError(IoError::Kind::Write, db.label() + ": site '" + moved.site.name + "' has no walk with id " +
                                              std::to_string(w.id));
  tx.commit();
}

std::int64_t ProjectFile::add_fingerprint(const std::string& site_name, Fingerprint& fp) {
  SqliteTransaction tx(impl_->db);
  ProjectRowWriter rows(impl_->db);
  const std::int64_t site_id = require_site(rows, impl_->db, site_name);
  const std::int64_t id = rows.insert_fingerprint(site_id, rows.next_seq("fingerprints", site_id), fp, 0);
  tx.commit();
  fp.id = id;  // only after the commit: a failed add leaves the caller's fingerprint untouched
  return id;
}

void ProjectFile::update_fingerprint(const Fingerprint& fp) {
  SqliteTransaction tx(impl_->db);
  ProjectRowWriter rows(impl_->db);
  if (fp.id <= 0 || !rows.update_fingerprint(fp))
    throw IoError(IoError::Kind::Write, impl_->db.label() + ": there is no fingerprint with id " + std::to_string(fp.id));
  tx.commit();
}

void ProjectFile::delete_fingerprint(std::int64_t id) {
  SqliteTransaction tx(impl_->db);
  SqliteStatement st = impl_->db.prepare("DELETE FROM fingerprints WHERE id = ?1");
  st.bind(1, id).run();
  if (impl_->db.changes() == 0)
    throw IoError(IoError::Kind::Write, impl_->db.label() + ": there is no fingerprint with id " + std::to_string(id));
  tx.commit();
}

std::int64_t ProjectFile::add_walk(const std::string& site_name, Walk& walk) {
  SqliteTransaction tx(impl_->db);
  ProjectRowWriter rows(impl_->db);
  const std::int64_t site_id = require_site(rows, impl_->db, site_name);
  const std::int64_t id = rows.insert_walk(site_id, rows.next_seq("walks", site_id), walk, 0);
  tx.commit();
  walk.id = id;
  return id;
}

void ProjectFile::delete_walk(std::int64_t id) {
  SqliteTransaction tx(impl_->db);
  SqliteStatement st = impl_->db.prepare("DELETE FROM walks WHERE id = ?1");
  st.bind(1, id).run();
  if (impl_->db.changes() == 0)
    throw IoError(IoError::Kind::Write, impl_->db.label() + ": there is no walk with id " + std::to_string(id));
  tx.commit();
}

void ProjectFile::save_calibration(CalibrationRecord& record) {
  SqliteTransaction tx(impl_->db);
  ProjectRowWriter rows(impl_->db);
  std::int64_t seq = rows.next_seq("calibrations", std::nullopt);
  if (record.id > 0) {
    SqliteStatement st = impl_->db.prepare("SELECT seq FROM calibrations WHERE id = ?1");
    st.bind(1, record.id);
    if (st.step()) seq = st.column_int64(0);  // replacing keeps its place in the list
  }
  const std::int64_t id = rows.put_calibration(seq, record, record.id);
  write_calibration_details(impl_->db, id, record);
  tx.commit();
  record.id = id;
}

void ProjectFile::set_project_name(const std::string& name) {
  SqliteTransaction tx(impl_->db);
  SqliteStatement st = impl_->db.prepare("UPDATE meta SET value = ?1 WHERE key = 'project_name'");
  st.bind(1, name).run();
  tx.commit();
}

std::optional<GpHyper> ProjectFile::cached_gp_hyper(const std::string& site_name, Component c,
                                                    std::uint64_t input_hash) const {
  ProjectRowWriter rows(impl_->db);
  const std::optional<std::int64_t> id = rows.find_site_id(site_name);
  if (!id) return std::nullopt;
  return read_gp_hyper(impl_->db, *id, c, input_hash);
}

void ProjectFile::store_gp_hyper(const std::string& site_name, Component c, std::uint64_t input_hash,
                                 const GpHyper& hyper) {
  SqliteTransaction tx(impl_->db);
  ProjectRowWriter rows(impl_->db);
  write_gp_hyper(impl_->db, require_site(rows, impl_->db, site_name), c, input_hash, hyper);
  tx.commit();
}

Project load_project(const fs::path& path) {
  try {
    return ProjectFile::open(path).load();
  } catch (const ProjectInUseError&) {
    return read_project_snapshot(path);
  }
}

Project read_project_snapshot(const fs::path& path) {
  check_project_file_header(path);
  SqliteDb db(path, SqliteDb::Mode::ReadOnly);
  check_project_meta(db);
  if (project_schema_needs_upgrade(db))
    throw IoError(IoError::Kind::NotLodestone,
                  display_path(path) + ": written by an older Lodestone and open elsewhere; close it there and "
                                       "open it once in this version to upgrade it");
  db.exec("BEGIN");
  try {
    Project p = read_project_rows(db);
    read_calibration_details(db, p);
    db.exec("COMMIT");
    return p;
  } catch (...) {
    db.exec_quietly("ROLLBACK");
    throw;
  }
}

void save_project(const Project& project, const fs::path& path) {
  require_parent_folder(path);
  // Replacing a project another window has open would send its later cells to a deleted file.
  const ProjectLock target = ProjectLock::acquire(path, ProjectLock::Scope::Exclusive);
  const fs::path temp = temp_path_beside(path);
  try {
    {
      ProjectFile file = ProjectFile::create(temp, ProjectFile::CreateMode::Overwrite);
      file.save(project);
    }  // closed here: SQLite has synced the committed data to disk before the rename
    replace_file(temp, path);
  } catch (...) {
    remove_with_journals(temp);
    throw;
  }
}

}  // namespace lodestone
