// gp_maps: the table and its writes and reads (see project_gp_cache.h for why only the fit is kept).
#include "io/project_gp_cache.h"

#include <cmath>
#include <string>

namespace lodestone {

namespace {

constexpr const char* kGpCacheSql = R"sql(
CREATE TABLE IF NOT EXISTS gp_maps (
  site_id           INTEGER NOT NULL REFERENCES sites(id) ON DELETE CASCADE,
  component         TEXT NOT NULL,      -- field component key, component_key(): "f", "h", "v", ...
  input_hash        TEXT NOT NULL,      -- 16 hex digits: the 64-bit hash is beyond SQLite's signed integer
  kernel            TEXT NOT NULL,
  mean_ut           REAL,
  signal_sd_ut      REAL,
  length_scale_m    REAL,
  noise_sd_ut       REAL,
  calibration_sd_ut REAL,
  reading_sd_ut     REAL,
  position_sd_m     REAL,
  PRIMARY KEY (site_id, component)
);
)sql";

std::string hex(std::uint64_t v) {
  std::string out(16, '0');
  for (int i = 15; i >= 0; --i, v >>= 4) out[static_cast<size_t>(i)] = "0123456789abcdef"[v & 0xf];
  return out;
}

}  // namespace

void ensure_gp_cache_table(SqliteDb& db) { db.exec(kGpCacheSql); }

void write_gp_hyper(SqliteDb& db, std::int64_t site_id, Component c, std::uint64_t input_hash, const GpHyper& h) {
  ensure_gp_cache_table(db);
  SqliteStatement st = db.prepare(
      "INSERT OR REPLACE INTO gp_maps(site_id, component, input_hash, kernel, mean_ut, signal_sd_ut, length_scale_m, "
      "noise_sd_ut, calibration_sd_ut, reading_sd_ut, position_sd_m) VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?11)");
  st.bind(1, site_id)
      .bind(2, std::string(component_key(c)))
      .bind(3, hex(input_hash))
      .bind(4, std::string(gp_kernel_key(h.kernel)))
      .bind(5, h.mean_ut)
      .bind(6, h.signal_sd_ut)
      .bind(7, h.length_scale_m)
      .bind(8, h.noise_sd_ut)
      .bind(9, h.calibration_sd_ut)
      .bind(10, h.reading_sd_ut)
      .bind(11, h.position_sd_m)
      .run();
}

std::optional<GpHyper> read_gp_hyper(SqliteDb& db, std::int64_t site_id, Component c, std::uint64_t input_hash) {
  if (!db.table_exists("gp_maps")) return std::nullopt;
  SqliteStatement st = db.prepare(
      "SELECT kernel, mean_ut, signal_sd_ut, length_scale_m, noise_sd_ut, calibration_sd_ut, reading_sd_ut, "
      "position_sd_m "
      "FROM gp_maps WHERE site_id = ?1 AND component = ?2 AND input_hash = ?3");
  st.bind(1, site_id).bind(2, std::string(component_key(c))).bind(3, hex(input_hash));
  if (!st.step()) return std::nullopt;
  const auto kernel = gp_kernel_from_key(st.column_text(0));
  if (!kernel) return std::nullopt;
  GpHyper h;
  h.kernel = *kernel;
  h.mean_ut = st.column_double(1);
  h.signal_sd_ut = st.column_double(2);
  h.length_scale_m = st.column_double(3);
  h.noise_sd_ut = st.column_double(4);
  h.calibration_sd_ut = st.column_double(5);
  h.reading_sd_ut = st.column_double(6);
  h.position_sd_m = st.column_double(7);
  const bool usable = std::isfinite(h.mean_ut) && h.signal_sd_ut > 0 && h.length_scale_m > 0 && h.noise_sd_ut >= 0 &&
                      h.calibration_sd_ut >= 0 && h.reading_sd_ut >= 0 && h.position_sd_m >= 0 && std::isfinite(h.signal_sd_ut) &&
                      std::isfinite(h.length_scale_m) && std::isfinite(h.noise_sd_ut) &&
                      std::isfinite(h.calibration_sd_ut) && std::isfinite(h.reading_sd_ut) && std::isfinite(h.position_sd_m);
  if (!usable) return std::nullopt;
  return h;
}

}  // namespace lodestone
