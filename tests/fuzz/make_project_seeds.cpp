// Writes the project-file fuzzer's file seeds into the folder given: the tiny project
// (tiny_project.h) in schema 2 and as a schema-1 file (no plan rotation column), each rewritten
// with 512-byte pages so a whole valid file stays small. Run by hand when the schema changes:
//   cmake --build build/fuzz --target make_project_seeds
//   build/fuzz/tests/fuzz/make_project_seeds tests/fuzz/corpus/project_file
#include <sqlite3.h>

#include <cstdio>
#include <filesystem>
#include <string>

#include "io/project_file.h"
#include "tiny_project.h"

namespace {

bool run_sql(const std::filesystem::path& file, const char* sql) {
  sqlite3* db = nullptr;
  bool ok = sqlite3_open(file.c_str(), &db) == SQLITE_OK;
  char* err = nullptr;
  ok = ok && sqlite3_exec(db, sql, nullptr, nullptr, &err) == SQLITE_OK;
  if (err) std::fprintf(stderr, "%s: %s\n", file.c_str(), err);
  sqlite3_free(err);
  sqlite3_close(db);
  return ok;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: make_project_seeds FOLDER\n");
    return 2;
  }
  const std::filesystem::path dir = argv[1];
  lodestone::Project p = lodestone::fuzz::tiny_project();
  const auto v2 = dir / "tiny.lodestone", v1 = dir / "tiny-schema1.lodestone";
  lodestone::save_project(p, v2);
  p.sites[0].site.plan.rotation_deg = 0.0;  // a schema-1 build cannot store a rotation
  lodestone::save_project(p, v1);
  const bool ok =
      run_sql(v2, "PRAGMA page_size = 512; VACUUM;") &&
      run_sql(v1, "ALTER TABLE sites DROP COLUMN plan_rotation_deg; DELETE FROM meta WHERE key = 'min_reader_version';"
                  "UPDATE meta SET value = '1' WHERE key = 'schema_version'; PRAGMA user_version = 1;"
                  "PRAGMA page_size = 512; VACUUM;");
  return ok ? 0 : 1;
}
