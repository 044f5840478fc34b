// Whole-file reads and temp-file-then-rename writes, with user-facing IoError messages.
// No POSIX calls: std::filesystem and fstreams only, so the core stays portable.
#include "io/file_access.h"

#include <atomic>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <fstream>
#include <random>
#include <sstream>
#include <system_error>

#include "io/io_error.h"

namespace lodestone {

namespace fs = std::filesystem;

std::string display_path(const fs::path& path) {
  const std::u8string u8 = path.u8string();
  return std::string(u8.begin(), u8.end());
}

namespace {

// Opens `path` for binary reading or throws NotFound with the reason the user can act on.
std::ifstream open_for_reading(const fs::path& path) {
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (!fs::exists(st)) throw IoError(IoError::Kind::NotFound, display_path(path) + ": no such file");
  if (fs::is_directory(st))
    throw IoError(IoError::Kind::NotFound, display_path(path) + ": is a folder, not a file");
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw IoError(IoError::Kind::NotFound,
                  display_path(path) + ": cannot be read (" + std::strerror(errno) + ")");
  }
  return in;
}

template <typename Container>
Container read_all(const fs::path& path) {
  std::ifstream in = open_for_reading(path);
  std::ostringstream buffer;
  buffer << in.rdbuf();
  if (in.bad()) throw IoError(IoError::Kind::Corrupt, display_path(path) + ": read error");
  const std::string text = std::move(buffer).str();
  return Container(text.begin(), text.end());
}

}  // namespace

std::string read_text_file(const fs::path& path) { return read_all<std::string>(path); }

std::vector<std::uint8_t> read_binary_file(const fs::path& path) {
  return read_all<std::vector<std::uint8_t>>(path);
}

void require_parent_folder(const fs::path& path) {
  const fs::path parent = path.parent_path();
  std::error_code ec;
  if (!parent.empty() && !fs::is_directory(parent, ec)) {
    throw IoError(IoError::Kind::Write,
                  display_path(path) + ": cannot save, the folder " + display_path(parent) + " does not exist");
  }
}

fs::path temp_path_beside(const fs::path& path) {
  // Random plus a process-wide counter: two writers in one process or two processes never collide.
  static std::atomic<unsigned> counter{0};
  std::random_device rd;
  std::mt19937_64 rng((static_cast<std::uint64_t>(rd()) << 32) ^
                      static_cast<std::uint64_t>(std::chrono::steady_clock::now().time_since_epoch().count()) ^
                      counter.fetch_add(1));
  for (int attempt = 0; attempt < 100; ++attempt) {
    std::ostringstream name;
    name << path.filename().string() << ".tmp-" << std::hex << (rng() & 0xffffffffffULL);
    fs::path candidate = path.parent_path() / name.str();
    std::error_code ec;
    if (!fs::exists(candidate, ec)) return candidate;
  }
  throw IoError(IoError::Kind::Write, display_path(path) + ": cannot find a free temporary file name");
}

void replace_file(const fs::path& from, const fs::path& to) {
  std::error_code ec;
  fs::rename(from, to, ec);
  if (ec) {
    throw IoError(IoError::Kind::Write,
                  display_path(to) + ": cannot replace the file (" + ec.message() + ")");
  }
}

void write_file_atomically(const fs::path& path, const std::function<void(std::ostream&)>& write) {
  require_parent_folder(path);
  const fs::path temp = temp_path_beside(path);
  try {
    {
      std::ofstream out(temp, std::ios::binary | std::ios::trunc);
      if (!out) {
        throw IoError(IoError::Kind::Write,
                      display_path(path) + ": cannot create a file in that folder (" + std::strerror(errno) + ")");
      }
      write(out);
      out.flush();
      if (!out) throw IoError(IoError::Kind::Write, display_path(path) + ": write failed (disk full?)");
    }
    // No fsync here (that needs POSIX); the rename still guarantees readers never see half a file.
    replace_file(temp, path);
  } catch (...) {
    std::error_code ec;
    fs::remove(temp, ec);
    throw;
  }
}

}  // namespace lodestone
