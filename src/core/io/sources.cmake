# Sources of core/io: the project file and the importers and exporters.
# The list is also published as a global property so tests/fuzz can build an instrumented copy.
set(_lodestone_io_sources
  file_access.cpp
  json_writer.cpp
  json_reader.cpp
  csv_reader.cpp
  csv_writer.cpp
  sqlite_db.cpp
  sample_blob.cpp
  project_schema.cpp
  project_rows.cpp
  project_positions.cpp
  project_file.cpp
  project_lock.cpp
  project_calibrations.cpp
  project_gp_cache.cpp
  fingerprint_csv.cpp
  walk_csv.cpp
  raw_log.cpp
  png_info.cpp
  ilc_import.cpp
  db_export.cpp
  gpkg_writer.cpp
  gpkg_export.cpp
)
set(_lodestone_io_relative ${_lodestone_io_sources})
list(TRANSFORM _lodestone_io_relative PREPEND io/)
target_sources(lodestone_core PRIVATE ${_lodestone_io_relative})
list(TRANSFORM _lodestone_io_sources PREPEND ${CMAKE_CURRENT_LIST_DIR}/)
set_property(GLOBAL PROPERTY LODESTONE_IO_SOURCES ${_lodestone_io_sources})
