// Row writers for re-framing a site (ProjectFile::replace_site_frame): a fingerprint's position and
// a walk's waypoints and poses rewritten in place, everything else of the rows untouched (the raw
// samples are never re-encoded, so moving a house of fingerprints costs only small updates).
#include "io/project_rows.h"

#include "io/sample_blob.h"

namespace lodestone {

bool ProjectRowWriter::update_fingerprint_position(std::int64_t site_id, std::int64_t id, const Point2& position) {
  SqliteStatement st = db_.prepare("UPDATE fingerprints SET x = ?3, y = ?4 WHERE id = ?1 AND site_id = ?2");
  st.bind(1, id).bind(2, site_id).bind(3, position.x).bind(4, position.y).run();
  return db_.changes() > 0;
}

bool ProjectRowWriter::update_walk_positions(std::int64_t site_id, const Walk& walk) {
  SqliteStatement find = db_.prepare("SELECT sample_count FROM walks WHERE id = ?1 AND site_id = ?2");
  find.bind(1, walk.id).bind(2, site_id);
  if (!find.step()) return false;
  const std::int64_t samples = find.column_int64(0);
  if (!walk.poses.empty() && static_cast<std::int64_t>(walk.poses.size()) != samples) {
    throw IoError(IoError::Kind::Write, db_.label() + ": walk '" + walk.name + "' has " +
                                            std::to_string(walk.poses.size()) + " poses for " +
                                            std::to_string(samples) + " stored samples");
  }
  SqliteStatement poses = db_.prepare("UPDATE walks SET poses = ?2 WHERE id = ?1");
  poses.bind(1, walk.id);
  if (walk.poses.empty()) poses.bind_null(2); else poses.bind_blob(2, encode_points(walk.poses));
  poses.run();
  SqliteStatement del = db_.prepare("DELETE FROM waypoints WHERE walk_id = ?1");
  del.bind(1, walk.id).run();
  SqliteStatement& wp = stmt(waypoint_insert_, "INSERT INTO waypoints(walk_id, seq, t, x, y) VALUES (?1, ?2, ?3, ?4, ?5)");
  for (std::size_t i = 0; i < walk.waypoints.size(); ++i) {
    const Waypoint& w = walk.waypoints[i];
    wp.bind(1, walk.id).bind(2, static_cast<std::int64_t>(i)).bind(3, w.t).bind(4, w.position.x)
        .bind(5, w.position.y).run();
  }
  return true;
}

}  // namespace lodestone
