// Row mapping for the project file. Writers bind every struct field to its column (NaN -> NULL);
// the reader loads each table in one ordered query and distributes rows by owner id, so loading a
// project costs a handful of queries regardless of its size.
#include "io/project_rows.h"

#include <limits>
#include <map>
#include <set>

#include "io/json_reader.h"
#include "io/json_writer.h"
#include "io/project_schema.h"
#include "io/sample_blob.h"

namespace lodestone {

namespace {

// Outlines are JSON [[x,y],...]: tiny, and readable in the sqlite3 shell when debugging a file.
std::string polygon_to_json(const Polygon& poly) {
  JsonWriter w;
  w.begin_array();
  for (const Point2& p : poly) w.begin_array().value(p.x).value(p.y).end_array();
  w.end_array();
  return w.str();
}

Polygon polygon_from_json(const std::string& text, const std::string& what) {
  const JsonValue v = parse_json(text, what);
  const JsonValue::Array* points = v.array();
  if (!points) throw IoError(IoError::Kind::Corrupt, what + ": outline is not a point list");
  Polygon poly;
  poly.reserve(points->size());
  for (const JsonValue& p : *points) {
    const JsonValue::Array* xy = p.array();
    // JSON has no NaN: the writer turned it into null, so read null back as NaN.
    const auto coord = [&](const JsonValue& c) {
      if (c.is_null()) return std::numeric_limits<double>::quiet_NaN();
      if (!c.number()) throw IoError(IoError::Kind::Corrupt, what + ": outline point is not numeric");
      return *c.number();
    };
    if (!xy || xy->size() != 2) throw IoError(IoError::Kind::Corrupt, what + ": outline point is not [x, y]");
    poly.push_back(Point2{coord((*xy)[0]), coord((*xy)[1])});
  }
  return poly;
}

// Binds fp's values to parameters first..first+19 (x .. note).
void bind_fingerprint_values(SqliteStatement& st, int first, const Fingerprint& fp) {
  st.bind(first, fp.position.x).bind(first + 1, fp.position.y).bind(first + 2, fp.room);
  for (int k = 0; k < kComponentCount; ++k) {
    st.bind(first + 3 + k, fp.mean[static_cast<std::size_t>(k)]);
    st.bind(first + 3 + kComponentCount + k, fp.stddev[static_cast<std::size_t>(k)]);
  }
  const int tail = first + 3 + 2 * kComponentCount;
  st.bind(tail, fp.sample_count).bind(tail + 1, fp.timestamp).bind(tail + 2, fp.sensor_id).bind(tail + 3, fp.note);
}

}  // namespace

SqliteStatement& ProjectRowWriter::stmt(std::optional<SqliteStatement>& slot, const char* sql) {
  if (!slot) slot.emplace(db_, sql);
  return *slot;
}

std::optional<std::int64_t> ProjectRowWriter::find_site_id(const std::string& name) {
  SqliteStatement st = db_.prepare("SELECT id FROM sites WHERE name = ?1");
  st.bind(1, name);
  if (!st.step()) return std::nullopt;
  return st.column_int64(0);
}

std::int64_t ProjectRowWriter::next_seq(const char* table, std::optional<std::int64_t> site_id) {
  const std::string sql = std::string("SELECT COALESCE(MAX(seq), -1) + 1 FROM ") + table +
                          (site_id ? " WHERE site_id = ?1" : "");
  SqliteStatement st = db_.prepare(sql);
  if (site_id) st.bind(1, *site_id);
  st.step();
  return st.column_int64(0);
}

std::int64_t ProjectRowWriter::insert_site(const Site& site, std::int64_t seq) {
  if (find_site_id(site.name))
    throw IoError(IoError::Kind::Write, db_.label() + ": there is already a site named '" + site.name + "'");
  SqliteStatement st = db_.prepare("INSERT INTO sites(seq, name) VALUES (?1, ?2)");
  st.bind(1, seq).bind(2, site.name).run();
  const std::int64_t id = db_.last_insert_rowid();
  update_site(id, site);
  return id;
}

void ProjectRowWriter::update_site(std::int64_t site_id, const Site& site) {
  SqliteStatement st = db_.prepare(
      "UPDATE sites SET name = ?2, plan_image_path = ?3, plan_image = ?4, width_px = ?5, height_px = ?6, "
      "metres_per_pixel = ?7, origin_u_px = ?8, origin_v_px = ?9, geo_lat_deg = ?10, geo_lon_deg = ?11, "
      "geo_rotation_deg = ?12, grid_cell_m = ?13, grid_origin_x = ?14, grid_origin_y = ?15, "
      "plan_rotation_deg = ?16 WHERE id = ?1");
  const FloorPlan& plan = site.plan;
  st.bind(1, site_id).bind(2, site.name).bind(3, plan.image_path);
  if (plan.image.empty()) st.bind_null(4); else st.bind_blob(4, plan.image);
  st.bind(5, plan.width_px).bind(6, plan.height_px).bind(7, plan.metres_per_pixel)
      .bind(8, plan.origin_u_px).bind(9, plan.origin_v_px);
  if (site.geo) {
    st.bind(10, site.geo->origin_lat_deg).bind(11, site.geo->origin_lon_deg).bind(12, site.geo->rotation_deg);
  } else {
    st.bind_null(10).bind_null(11).bind_null(12);
  }
  st.bind(13, site.grid_cell_m).bind(14, site.grid_origin.x).bind(15, site.grid_origin.y)
      .bind(16, plan.rotation_deg).run();
  write_shapes(site_id, site);
  update_min_reader_version(db_);
}

void ProjectRowWriter::write_shapes(std::int64_t site_id, const Site& site) {
  SqliteStatement del_rooms = db_.prepare("DELETE FROM rooms WHERE site_id = ?1");
  del_rooms.bind(1, site_id).run();
  SqliteStatement del_obstacles = db_.prepare("DELETE FROM obstacles WHERE site_id = ?1");
  del_obstacles.bind(1, site_id).run();
  SqliteStatement room = db_.prepare("INSERT INTO rooms(site_id, seq, name, outline) VALUES (?1, ?2, ?3, ?4)");
  for (std::size_t i = 0; i < site.rooms.size(); ++i) {
    room.bind(1, site_id).bind(2, static_cast<std::int64_t>(i)).bind(3, site.rooms[i].name)
        .bind(4, polygon_to_json(site.rooms[i].outline)).run();
  }
  SqliteStatement obstacle = db_.prepare("INSERT INTO obstacles(site_id, seq, outline) VALUES (?1, ?2, ?3)");
  for (std::size_t i = 0; i < site.obstacles.size(); ++i)
    obstacle.bind(1, site_id).bind(2, static_cast<std::int64_t>(i)).bind(3, polygon_to_json(site.obstacles[i])).run();
}

std::int64_t ProjectRowWriter::insert_fingerprint(std::int64_t site_id, std::int64_t seq, const Fingerprint& fp,
                                                  std::int64_t id) {
  SqliteStatement& st = stmt(fp_insert_, "INSERT INTO fingerprints(id, site_id, seq, x, y, room, mean_xs, mean_ys, "
                                         "mean_zs, mean_f, mean_hs, mean_v, mean_h, sd_xs, sd_ys, sd_zs, sd_f, sd_hs, "
                                         "sd_v, sd_h, sample_count, timestamp, sensor_id, note) VALUES (?1, ?2, ?3, "
                                         "?4, ?5, ?6, ?7, ?8, ?9, ?10, ?11, ?12, ?13, ?14, ?15, ?16, ?17, ?18, ?19, "
                                         "?20, ?21, ?22, ?23, ?24)");
  if (id > 0) st.bind(1, id); else st.bind_null(1);
  st.bind(2, site_id).bind(3, seq);
  bind_fingerprint_values(st, 4, fp);
  st.run();
  const std::int64_t new_id = db_.last_insert_rowid();
  write_fingerprint_samples(new_id, fp);
  return new_id;
}

void ProjectRowWriter::write_fingerprint_samples(std::int64_t fp_id, const Fingerprint& fp) {
  if (fp.samples.empty()) return;
  SqliteStatement& st = stmt(fp_samples_insert_,
                             "INSERT OR REPLACE INTO fingerprint_samples(fingerprint_id, sample_count, data) "
                             "VALUES (?1, ?2, ?3)");
  st.bind(1, fp_id).bind(2, static_cast<std::int64_t>(fp.samples.size())).bind_blob(3, encode_samples(fp.samples)).run();
}

bool ProjectRowWriter::update_fingerprint(const Fingerprint& fp) {
  SqliteStatement st = db_.prepare(
      "UPDATE fingerprints SET x = ?2, y = ?3, room = ?4, mean_xs = ?5, mean_ys = ?6, mean_zs = ?7, mean_f = ?8, "
      "mean_hs = ?9, mean_v = ?10, mean_h = ?11, sd_xs = ?12, sd_ys = ?13, sd_zs = ?14, sd_f = ?15, sd_hs = ?16, "
      "sd_v = ?17, sd_h = ?18, sample_count = ?19, timestamp = ?20, sensor_id = ?21, note = ?22 WHERE id = ?1");
  st.bind(1, fp.id);
  bind_fingerprint_values(st, 2, fp);
  st.run();
  if (db_.changes() == 0) return false;
  SqliteStatement del = db_.prepare("DELETE FROM fingerprint_samples WHERE fingerprint_id = ?1");
  del.bind(1, fp.id).run();
  write_fingerprint_samples(fp.id, fp);
  return true;
}

std::int64_t ProjectRowWriter::insert_walk(std::int64_t site_id, std::int64_t seq, const Walk& walk, std::int64_t id) {
  const auto mismatch = [&](const char* what, std::size_t n) {
    throw IoError(IoError::Kind::Write, db_.label() + ": walk '" + walk.name + "' has " + std::to_string(n) + " " +
                                            what + " for " + std::to_string(walk.samples.size()) +
                                            " samples (must be none or one per sample)");
  };
  if (!walk.poses.empty() && walk.poses.size() != walk.samples.size()) mismatch("poses", walk.poses.size());
  if (!walk.rooms.empty() && walk.rooms.size() != walk.samples.size()) mismatch("room labels", walk.rooms.size());

  SqliteStatement st = db_.prepare(
      "INSERT INTO walks(id, site_id, seq, name, sensor_id, sample_count, samples, poses) "
      "VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8)");
  if (id > 0) st.bind(1, id); else st.bind_null(1);
  st.bind(2, site_id).bind(3, seq).bind(4, walk.name).bind(5, walk.sensor_id)
      .bind(6, static_cast<std::int64_t>(walk.samples.size())).bind_blob(7, encode_samples(walk.samples));
  if (walk.poses.empty()) st.bind_null(8); else st.bind_blob(8, encode_points(walk.poses));
  st.run();
  const std::int64_t walk_id = db_.last_insert_rowid();

  SqliteStatement& wp = stmt(waypoint_insert_, "INSERT INTO waypoints(walk_id, seq, t, x, y) VALUES (?1, ?2, ?3, ?4, ?5)");
  for (std::size_t i = 0; i < walk.waypoints.size(); ++i) {
    const Waypoint& w = walk.waypoints[i];
    wp.bind(1, walk_id).bind(2, static_cast<std::int64_t>(i)).bind(3, w.t).bind(4, w.position.x)
        .bind(5, w.position.y).run();
  }
  SqliteStatement& run = stmt(room_run_insert_,
                              "INSERT INTO walk_rooms(walk_id, first_sample, count, room) VALUES (?1, ?2, ?3, ?4)");
  for (std::size_t i = 0; i < walk.rooms.size();) {
    std::size_t j = i + 1;
    while (j < walk.rooms.size() && walk.rooms[j] == walk.rooms[i]) ++j;
    run.bind(1, walk_id).bind(2, static_cast<std::int64_t>(i)).bind(3, static_cast<std::int64_t>(j - i))
        .bind(4, walk.rooms[i]).run();
    i = j;
  }
  return walk_id;
}

std::int64_t ProjectRowWriter::put_calibration(std::int64_t seq, const CalibrationRecord& c, std::int64_t id) {
  SqliteStatement st = db_.prepare(
      "INSERT OR REPLACE INTO calibrations(id, seq, sensor_id, model, offset_x, offset_y, offset_z, m00, m01, m02, "
      "m10, m11, m12, m20, m21, m22, field_strength_ut, fit_error_pct, date, sample_count) VALUES (?1, ?2, ?3, ?4, "
      "?5, ?6, ?7, ?8, ?9, ?10, ?11, ?12, ?13, ?14, ?15, ?16, ?17, ?18, ?19, ?20)");
  if (id > 0) st.bind(1, id); else st.bind_null(1);
  st.bind(2, seq).bind(3, c.sensor_id).bind(4, c.model).bind(5, c.offset.x()).bind(6, c.offset.y())
      .bind(7, c.offset.z());
  for (int k = 0; k < 9; ++k) st.bind(8 + k, c.matrix[static_cast<std::size_t>(k)]);
  st.bind(17, c.field_strength_ut).bind(18, c.fit_error_pct).bind(19, c.date).bind(20, c.sample_count).run();
  return db_.last_insert_rowid();
}

// ---- reading ----

namespace {

void read_sites(SqliteDb& db, Project& project, std::map<std::int64_t, std::size_t>& index) {
  SqliteStatement st = db.prepare(
      "SELECT id, name, plan_image_path, plan_image, width_px, height_px, metres_per_pixel, origin_u_px, "
      "origin_v_px, geo_lat_deg, geo_lon_deg, geo_rotation_deg, grid_cell_m, grid_origin_x, grid_origin_y, "
      "plan_rotation_deg FROM sites ORDER BY seq, id");
  while (st.step()) {
    SiteData data;
    Site& s = data.site;
    s.name = st.column_text(1);
    s.plan.image_path = st.column_text(2);
    s.plan.image = st.column_blob(3);
    s.plan.width_px = static_cast<int>(st.column_int64(4));
    s.plan.height_px = static_cast<int>(st.column_int64(5));
    s.plan.metres_per_pixel = st.column_double(6);
    s.plan.origin_u_px = st.column_double(7);
    s.plan.origin_v_px = st.column_double(8);
    if (!st.is_null(9))
      s.geo = GeoReference{st.column_double(9), st.column_double(10), st.column_double(11)};
    s.grid_cell_m = st.column_double(12);
    s.grid_origin = Point2{st.column_double(13), st.column_double(14)};
    s.plan.rotation_deg = st.is_null(15) ? 0.0 : st.column_double(15);
    index[st.column_int64(0)] = project.sites.size();
    project.sites.push_back(std::move(data));
  }
}

void read_shapes(SqliteDb& db, Project& project, const std::map<std::int64_t, std::size_t>& index) {
  const std::string what = db.label() + ": room outline";
  SqliteStatement rooms = db.prepare("SELECT site_id, name, outline FROM rooms ORDER BY site_id, seq");
  while (rooms.step()) {
    const auto it = index.find(rooms.column_int64(0));
    if (it == index.end()) continue;  // orphan row (foreign keys off in some other tool): ignore
    project.sites[it->second].site.rooms.push_back(Room{rooms.column_text(1), polygon_from_json(rooms.column_text(2), what)});
  }
  SqliteStatement obstacles = db.prepare("SELECT site_id, outline FROM obstacles ORDER BY site_id, seq");
  while (obstacles.step()) {
    const auto it = index.find(obstacles.column_int64(0));
    if (it == index.end()) continue;
    project.sites[it->second].site.obstacles.push_back(polygon_from_json(obstacles.column_text(1), what));
  }
}

void read_fingerprints(SqliteDb& db, Project& project, const std::map<std::int64_t, std::size_t>& index) {
  SqliteStatement st = db.prepare(
      "SELECT f.id, f.site_id, f.x, f.y, f.room, f.mean_xs, f.mean_ys, f.mean_zs, f.mean_f, f.mean_hs, f.mean_v, "
      "f.mean_h, f.sd_xs, f.sd_ys, f.sd_zs, f.sd_f, f.sd_hs, f.sd_v, f.sd_h, f.sample_count, f.timestamp, "
      "f.sensor_id, f.note, s.sample_count, s.data FROM fingerprints f "
      "LEFT JOIN fingerprint_samples s ON s.fingerprint_id = f.id ORDER BY f.site_id, f.seq, f.id");
  while (st.step()) {
    const auto it = index.find(st.column_int64(1));
    if (it == index.end()) continue;
    Fingerprint fp;
    fp.id = st.column_int64(0);
    fp.position = Point2{st.column_double(2), st.column_double(3)};
    fp.room = st.column_text(4);
    for (int k = 0; k < kComponentCount; ++k) {
      fp.mean[static_cast<std::size_t>(k)] = st.column_double(5 + k);
      fp.stddev[static_cast<std::size_t>(k)] = st.column_double(12 + k);
    }
    fp.sample_count = static_cast<int>(st.column_int64(19));
    fp.timestamp = st.column_double(20);
    fp.sensor_id = st.column_text(21);
    fp.note = st.column_text(22);
    if (!st.is_null(24)) {
      const std::string what = db.label() + ": fingerprint " + std::to_string(fp.id);
      fp.samples = decode_samples(st.blob_data(24), st.blob_size(24), what);
      if (static_cast<std::int64_t>(fp.samples.size()) != st.column_int64(23))
        throw IoError(IoError::Kind::Corrupt, what + ": stored data is damaged (sample count mismatch)");
    }
    project.sites[it->second].fingerprints.push_back(std::move(fp));
  }
}

void read_walks(SqliteDb& db, Project& project, const std::map<std::int64_t, std::size_t>& index) {
  std::map<std::int64_t, Walk*> walks;  // pointers stay valid: each site's vector is filled here once
  {
    SqliteStatement st = db.prepare(
        "SELECT id, site_id, name, sensor_id, sample_count, samples, poses FROM walks ORDER BY site_id, seq, id");
    while (st.step()) {
      const auto it = index.find(st.column_int64(1));
      if (it == index.end()) continue;
      Walk w;
      w.id = st.column_int64(0);
      w.name = st.column_text(2);
      w.sensor_id = st.column_text(3);
      const std::string what = db.label() + ": walk '" + w.name + "'";
      w.samples = decode_samples(st.blob_data(5), st.blob_size(5), what);
      if (static_cast<std::int64_t>(w.samples.size()) != st.column_int64(4))
        throw IoError(IoError::Kind::Corrupt, what + ": stored data is damaged (sample count mismatch)");
      if (!st.is_null(6)) {
        w.poses = decode_points(st.blob_data(6), st.blob_size(6), what);
        if (w.poses.size() != w.samples.size())
          throw IoError(IoError::Kind::Corrupt, what + ": stored data is damaged (pose count mismatch)");
      }
      project.sites[it->second].walks.push_back(std::move(w));
    }
  }
  for (SiteData& s : project.sites)
    for (Walk& w : s.walks) walks[w.id] = &w;

  SqliteStatement wp = db.prepare("SELECT walk_id, t, x, y FROM waypoints ORDER BY walk_id, seq");
  while (wp.step()) {
    const auto it = walks.find(wp.column_int64(0));
    if (it == walks.end()) continue;
    it->second->waypoints.push_back(Waypoint{wp.column_double(1), Point2{wp.column_double(2), wp.column_double(3)}});
  }
  SqliteStatement runs = db.prepare("SELECT walk_id, first_sample, count, room FROM walk_rooms ORDER BY walk_id, first_sample");
  while (runs.step()) {
    const auto it = walks.find(runs.column_int64(0));
    if (it == walks.end()) continue;
    Walk& w = *it->second;
    const std::int64_t first = runs.column_int64(1), count = runs.column_int64(2);
    const auto n = static_cast<std::int64_t>(w.samples.size());
    if (first < 0 || count < 0 || first + count > n)
      throw IoError(IoError::Kind::Corrupt, db.label() + ": walk '" + w.name + "': room labels out of range");
    w.rooms.resize(w.samples.size());
    const std::string room = runs.column_text(3);
    for (std::int64_t i = first; i < first + count; ++i) w.rooms[static_cast<std::size_t>(i)] = room;
  }
}

void read_calibrations(SqliteDb& db, Project& project) {
  SqliteStatement st = db.prepare(
      "SELECT id, sensor_id, model, offset_x, offset_y, offset_z, m00, m01, m02, m10, m11, m12, m20, m21, m22, "
      "field_strength_ut, fit_error_pct, date, sample_count FROM calibrations ORDER BY seq, id");
  while (st.step()) {
    CalibrationRecord c;
    c.id = st.column_int64(0);
    c.sensor_id = st.column_text(1);
    c.model = st.column_text(2);
    c.offset = Vec3(st.column_double(3), st.column_double(4), st.column_double(5));
    for (int k = 0; k < 9; ++k) c.matrix[static_cast<std::size_t>(k)] = st.column_double(6 + k);
    c.field_strength_ut = st.column_double(15);
    c.fit_error_pct = st.column_double(16);
    c.date = st.column_double(17);
    c.sample_count = static_cast<int>(st.column_int64(18));
    project.calibrations.push_back(std::move(c));
  }
}

}  // namespace

Project read_project_rows(SqliteDb& db) {
  Project project;
  {
    SqliteStatement st = db.prepare("SELECT value FROM meta WHERE key = 'project_name'");
    if (st.step()) project.name = st.column_text(0);
  }
  std::map<std::int64_t, std::size_t> index;
  read_sites(db, project, index);
  read_shapes(db, project, index);
  read_fingerprints(db, project, index);
  read_walks(db, project, index);
  read_calibrations(db, project);
  return project;
}

}  // namespace lodestone
