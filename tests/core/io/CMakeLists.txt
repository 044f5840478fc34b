# Tests of core/io: project file, importers and exporters (owned with src/core/io).
lodestone_gtest(test_core_io
  test_json.cpp
  test_csv.cpp
  test_project_file.cpp
  test_project_frame.cpp
  test_project_gp_cache.cpp
  test_walk_csv.cpp
  test_ilc_import.cpp
  test_db_export.cpp
  test_gpkg_export.cpp
  test_raw_log.cpp
)
