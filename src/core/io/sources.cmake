# Sources of core/io: the project file and the importers and exporters.
target_sources(lodestone_core PRIVATE
  io/file_access.cpp
  io/json_writer.cpp
  io/json_reader.cpp
  io/csv_reader.cpp
  io/csv_writer.cpp
  io/sqlite_db.cpp
  io/sample_blob.cpp
  io/project_schema.cpp
  io/project_rows.cpp
  io/project_positions.cpp
  io/project_file.cpp
  io/project_lock.cpp
  io/project_calibrations.cpp
  io/project_gp_cache.cpp
  io/fingerprint_csv.cpp
  io/walk_csv.cpp
  io/raw_log.cpp
  io/png_info.cpp
  io/ilc_import.cpp
  io/db_export.cpp
)
