// The GP map cache of the project file: the fitted hyper-parameters of each site's map per field
// component, with a hash of the inputs they were fitted to. Fitting (likelihood search and
// cross-validation) is the slow part of a GP map; building the map from known hyper-parameters
// takes milliseconds, so the cache keeps the fit and the map is rebuilt from it on open.
#pragma once

#include <cstdint>
#include <optional>

#include "field/field_components.h"
#include "gpmap/gp_model.h"
#include "io/sqlite_db.h"

namespace lodestone {

// A side table, gp_maps (one row per site and component, deleted with the site), created on the
// first write: builds that predate it open and rewrite the file unchanged (they ignore the table),
// and a file without it simply has no cached map.
void ensure_gp_cache_table(SqliteDb& db);

// Replaces the cached fit of (site_id, c).
void write_gp_hyper(SqliteDb& db, std::int64_t site_id, Component c, std::uint64_t input_hash, const GpHyper& h);

// The cached fit of (site_id, c) when it was made from inputs with this hash; nullopt when there
// is none, it is stale, or a stored value is unusable (a damaged row is a cache miss, not an error).
std::optional<GpHyper> read_gp_hyper(SqliteDb& db, std::int64_t site_id, Component c, std::uint64_t input_hash);

}  // namespace lodestone
