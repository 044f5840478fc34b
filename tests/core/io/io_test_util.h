// Shared helpers for the core/io tests: a self-deleting unique temp folder, file helpers, the
// dataset path, and an "expect this IoError kind and message" check.
#pragma once

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>

#include "io/io_error.h"

namespace lodestone::test {

class TempDir {
 public:
  TempDir() {
    std::random_device rd;
    const auto stamp = std::chrono::steady_clock::now().time_since_epoch().count();
    path_ = std::filesystem::temp_directory_path() /
            ("lodestone-io-test-" + std::to_string(stamp) + "-" + std::to_string(rd()));
    std::filesystem::create_directories(path_);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

 private:
  std::filesystem::path path_;
};

inline void write_file(const std::filesystem::path& p, const std::string& bytes) {
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out << bytes;
}

inline std::string read_file(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

inline std::filesystem::path dataset(const std::string& relative) {
  return std::filesystem::path(LODESTONE_DATASETS) / relative;
}

// Runs f, expects an IoError of `kind` whose message contains `needle`; returns the message.
template <typename F>
std::string expect_io_error(F&& f, IoError::Kind kind, const std::string& needle = "") {
  try {
    f();
  } catch (const IoError& e) {
    EXPECT_EQ(static_cast<int>(e.kind()), static_cast<int>(kind)) << e.what();
    if (!needle.empty()) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
    return e.what();
  }
  ADD_FAILURE() << "expected an IoError";
  return {};
}

}  // namespace lodestone::test
