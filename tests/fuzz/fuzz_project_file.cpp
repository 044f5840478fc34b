// libFuzzer target for opening a project file as the GUI and every CLI verb do (ProjectFile::open,
// then load). The input is written to a temp file on tmpfs, unique to this process and removed
// after each input. Two kinds of input:
//  - one starting with the SQLite magic is the file itself (mutated bytes of a real project);
//  - anything else is SQL run on a copy of a small valid project first, as another program could
//    edit a file; byte mutations alone rarely get past SQLite's own checks to our row decoders.
//    That SQL runs with a guard: no ATTACH, VACUUM or PRAGMA beyond a few, bounded length and
//    steps, so it cannot touch any other file or spin.
#include <sqlite3.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "io/file_access.h"
#include "io/project_file.h"
#include "io_fuzz_harness.h"
#include "tiny_project.h"

namespace {

using namespace lodestone;
namespace fs = std::filesystem;

const fs::path& temp_project() {
  static const fs::path path = [] {
    std::error_code ec;
    const fs::path dir = fs::is_directory("/dev/shm", ec) ? fs::path("/dev/shm") : fs::temp_directory_path();
    return dir / ("lodestone-fuzz-" + std::to_string(::getpid()) + ".lodestone");
  }();
  return path;
}

void remove_temp_files() {
  std::error_code ec;
  for (const char* suffix : {"", "-journal", "-wal", "-shm", "-lock"}) {
    fs::path p = temp_project();
    p += suffix;
    fs::remove(p, ec);
  }
}

void write_temp(const void* data, std::size_t size) {
  std::ofstream out(temp_project(), std::ios::binary | std::ios::trunc);
  out.write(static_cast<const char*>(data), static_cast<std::streamsize>(size));
  fuzz::check(static_cast<bool>(out), "temp file written");
}

// The bytes of a valid project with every table filled, made once.
const std::vector<std::uint8_t>& template_bytes() {
  static const std::vector<std::uint8_t> bytes = [] {
    remove_temp_files();
    save_project(fuzz::tiny_project(), temp_project());
    // 512-byte pages: a fifth of the bytes to write and read back per input.
    sqlite3* db = nullptr;
    fuzz::check(sqlite3_open(temp_project().c_str(), &db) == SQLITE_OK &&
                    sqlite3_exec(db, "PRAGMA page_size = 512; VACUUM;", nullptr, nullptr, nullptr) == SQLITE_OK,
                "template written");
    sqlite3_close(db);
    std::vector<std::uint8_t> b = read_binary_file(temp_project());
    remove_temp_files();
    std::atexit(remove_temp_files);
    return b;
  }();
  return bytes;
}

int guard(void* steps, int action, const char* a, const char*, const char*, const char*) {
  (void)steps;
  if (action == SQLITE_ATTACH || action == SQLITE_DETACH) return SQLITE_DENY;
  if (action == SQLITE_PRAGMA) {
    static const char* const kAllowed[] = {"user_version", "application_id", "writable_schema", "foreign_keys"};
    for (const char* name : kAllowed)
      if (a && sqlite3_stricmp(a, name) == 0) return SQLITE_OK;
    return SQLITE_DENY;
  }
  return SQLITE_OK;
}

int step_budget(void* steps) { return ++*static_cast<int*>(steps) > 2000 ? 1 : 0; }

bool mentions(std::string_view sql, std::string_view word) {
  return std::search(sql.begin(), sql.end(), word.begin(), word.end(), [](char x, char y) {
           return std::toupper(static_cast<unsigned char>(x)) == y;
         }) != sql.end();
}

// Runs the input as SQL on the template; false when SQLite refused it (nothing to open then).
bool edit_template(std::string_view sql) {
  if (mentions(sql, "VACUUM") || mentions(sql, "ATTACH")) return false;  // could write other files
  const std::vector<std::uint8_t>& base = template_bytes();
  write_temp(base.data(), base.size());
  sqlite3* db = nullptr;
  if (sqlite3_open_v2(temp_project().c_str(), &db, SQLITE_OPEN_READWRITE, nullptr) != SQLITE_OK) {
    sqlite3_close(db);
    return false;
  }
  int steps = 0;
  sqlite3_limit(db, SQLITE_LIMIT_ATTACHED, 0);
  sqlite3_limit(db, SQLITE_LIMIT_LENGTH, 1 << 20);
  sqlite3_set_authorizer(db, guard, &steps);
  sqlite3_progress_handler(db, 1000, step_budget, &steps);
  const std::string text(sql);
  const bool ok = sqlite3_exec(db, text.c_str(), nullptr, nullptr, nullptr) == SQLITE_OK;
  sqlite3_close(db);
  return ok;
}

void check_project(const Project& p) {
  for (const SiteData& s : p.sites)
    for (const Walk& w : s.walks) {
      fuzz::check(w.poses.empty() || w.poses.size() == w.samples.size(), "poses empty or one per sample");
      fuzz::check(w.rooms.empty() || w.rooms.size() == w.samples.size(), "rooms empty or one per sample");
    }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static constexpr char kMagic[] = "SQLite format 3";
  const std::string_view input = fuzz::text_of(data, size);
  if (input.substr(0, sizeof kMagic) == std::string_view(kMagic, sizeof kMagic)) {
    write_temp(data, size);
  } else if (!edit_template(input)) {
    remove_temp_files();
    return 0;
  }
  const auto project = fuzz::read_or_reject([&] {
    ProjectFile file = ProjectFile::open(temp_project());
    return file.load();
  });
  if (project) check_project(*project);
  remove_temp_files();
  return 0;
}
