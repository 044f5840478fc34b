// The *.lodestone project file: one SQLite database holding sites (plan, rooms, obstacles),
// fingerprints with their raw samples, walks and calibrations. Schema: io/project_schema.cpp.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "field/field_components.h"
#include "gpmap/gp_model.h"
#include "io/io_error.h"
#include "io/project_lock.h"
#include "survey/project.h"

namespace lodestone {

// An open project file. Every write method runs in one transaction: after an exception the file
// is exactly as before the call, and after a crash (even SIGKILL) every committed call is there.
// While open the file is in WAL mode (a commit appends to "<file>-wal", no rewrite of the project)
// and held by "<file>-lock" (io/project_lock.h: released by the kernel when the process dies, so a
// crash leaves no stale lock): an open from another process throws ProjectInUseError. Closing
// checkpoints and removes the WAL and returns the file to a rollback journal, so a closed project
// is one single file that can be copied or mailed. Opening never writes to a file it refuses
// (newer schema, foreign or damaged). Move-only; the file closes when the object is destroyed.
//
// Ids: Fingerprint::id, Walk::id and CalibrationRecord::id are the file's row ids. The add_*
// methods set them; save() keeps every non-zero id that is unique in its table and assigns new
// ones to the rest (load() after save() shows them). Ids are never reused after a delete.
class ProjectFile {
 public:
  enum class CreateMode { FailIfExists, Overwrite };

  // A new, empty project. FailIfExists: IoError Write if `path` exists.
  static ProjectFile create(const std::filesystem::path& path, CreateMode mode = CreateMode::FailIfExists);
  // An existing project. IoError NotFound (missing), NotLodestone (not SQLite, or SQLite without
  // the Lodestone meta table), NewerVersion (a schema this build cannot read: io/project_schema.h),
  // Corrupt (empty, cut off, damaged), ProjectInUseError (open in another process; handles within
  // one process share the lock). An accepted older schema is upgraded in place (one transaction).
  static ProjectFile open(const std::filesystem::path& path);

  ProjectFile(ProjectFile&&) noexcept;
  ProjectFile& operator=(ProjectFile&&) noexcept;
  ProjectFile(const ProjectFile&) = delete;
  ProjectFile& operator=(const ProjectFile&) = delete;
  ~ProjectFile();

  const std::filesystem::path& path() const;

  // Everything in the file, sites/fingerprints/walks/calibrations in stored order.
  Project load() const;
  // Replaces the whole content with `project` (one transaction). Site names must be unique.
  void save(const Project& project);

  // A new site with its plan, rooms, obstacles (no fingerprints or walks). IoError Write if the
  // name is taken.
  void add_site(const Site& site);
  // Replaces the stored site of the same name (plan, rooms, obstacles, geo, grid), keeping its
  // fingerprints and walks.
  void update_site(const Site& site);
  void delete_site(const std::string& site_name);  // with its fingerprints and walks
  // A re-framed site (survey/plan_scale.h reframe_site) in ONE transaction: the site row and its
  // shapes as update_site(), the position of every fingerprint and the waypoints and poses of
  // every walk of `moved` (matched by id; values, samples and names untouched). IoError Write,
  // and the file keeps the old frame entirely, when the site or any of those ids is not there.
  void replace_site_frame(const SiteData& moved);

  // Appends one fingerprint (with its raw samples) to the named site; sets and returns fp.id.
  std::int64_t add_fingerprint(const std::string& site_name, Fingerprint& fp);
  // Rewrites the fingerprint with id fp.id (values and samples). IoError Write if there is none.
  void update_fingerprint(const Fingerprint& fp);
  void delete_fingerprint(std::int64_t id);  // IoError Write if there is none

  // Appends a walk to the named site; sets and returns walk.id.
  std::int64_t add_walk(const std::string& site_name, Walk& walk);
  void delete_walk(std::int64_t id);

  // Inserts (id 0: a new id is set in `record`) or replaces the calibration with record.id.
  void save_calibration(CalibrationRecord& record);

  void set_project_name(const std::string& name);

  // The GP map cache (io/project_gp_cache.h): the hyper-parameters fitted to the named site's
  // component c from inputs with hash input_hash (gpmap/gp_site_map.h gp_input_hash), or nullopt
  // when none are stored for those inputs. store_gp_hyper replaces the site's entry for c; IoError
  // Write when there is no such site.
  std::optional<GpHyper> cached_gp_hyper(const std::string& site_name, Component c, std::uint64_t input_hash) const;
  void store_gp_hyper(const std::string& site_name, Component c, std::uint64_t input_hash, const GpHyper& hyper);

 private:
  struct Impl;
  explicit ProjectFile(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

// ProjectFile::open(path).load(); when another process holds the project (a Lodestone window
// recording into it), read_project_snapshot(path) instead: readers never need the lock.
Project load_project(const std::filesystem::path& path);
// Everything committed in the file, read through a read-only SQLite connection without taking the
// project lock and without writing anything (no WAL switch, no schema upgrade): one consistent
// snapshot even while the holder commits (WAL). The same format checks as open(); IoError
// NotLodestone for a file written in an older schema that its holder has not upgraded.
Project read_project_snapshot(const std::filesystem::path& path);
// Writes `project` into a new temp file in the same folder, then renames it over `path`: a crash
// or a full disk never leaves a half-written project (the old file stays intact until the rename).
// ProjectInUseError when `path` is open elsewhere (replacing it would lose that window's cells).
void save_project(const Project& project, const std::filesystem::path& path);

}  // namespace lodestone
