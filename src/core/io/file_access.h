// Whole-file reads and crash-safe writes (temp file in the same folder, then rename) shared by
// every importer and exporter in core/io; all failures become IoError naming the file.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <iosfwd>
#include <string>
#include <vector>

namespace lodestone {

// The path as it should appear in a user-facing message (UTF-8).
std::string display_path(const std::filesystem::path& path);

// Whole-file reads. Missing, a folder, or unreadable: IoError NotFound.
std::string read_text_file(const std::filesystem::path& path);
std::vector<std::uint8_t> read_binary_file(const std::filesystem::path& path);

// IoError Write "<path>: the folder <parent> does not exist" unless the parent folder exists.
void require_parent_folder(const std::filesystem::path& path);

// An unused name beside `path` ("<name>.tmp-<random>"): same folder, so the final rename is atomic.
std::filesystem::path temp_path_beside(const std::filesystem::path& path);

// Renames `from` over `to`, replacing it; IoError Write on failure.
void replace_file(const std::filesystem::path& from, const std::filesystem::path& to);

// Streams `write` into a temp file beside `path`, then renames it over `path`. On any failure,
// including an exception thrown by `write`, the temp file is removed and `path` is left as it was.
void write_file_atomically(const std::filesystem::path& path,
                           const std::function<void(std::ostream&)>& write);

}  // namespace lodestone
