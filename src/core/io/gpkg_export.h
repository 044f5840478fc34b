// GeoPackage exports (export --format gpkg) of a site for QGIS, GDAL and other GIS tools: the
// fingerprints as a point layer, rooms and obstacles as polygon layers, or a GP field grid.
#pragma once

#include <filesystem>

#include "field/field_grid.h"
#include "survey/project.h"

namespace lodestone {

// Layers (feature tables), in EPSG:4326 (x = longitude, y = latitude) when the site has a
// geo-reference (io/db_export.h site_to_wgs84), otherwise in the local engineering CRS of
// io/gpkg_writer.h (site metres):
//   fingerprints  POINT    id, x_m, y_m (site metres), room, n, timestamp (Unix s), sensor_id, note,
//                          the means X_uT .. H_uT and sds sd_X_uT .. sd_H_uT (NULL when unavailable)
//   rooms         POLYGON  name, area_m2
//   obstacles     POLYGON  area_m2
// Written to a temp file beside `path` and renamed over it: never a half-written GeoPackage.
void export_gpkg(const std::filesystem::path& path, const SiteData& site);

// One POINT layer "field_grid": x_m, y_m and "<C>_mean_uT", "<C>_sd_uT" per layer of the grid (the
// names of io/db_export.h export_grid), plus the rooms and obstacles layers as above.
void export_grid_gpkg(const std::filesystem::path& path, const Site& site, const FieldGrid& grid);

}  // namespace lodestone
