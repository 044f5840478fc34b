// Running lodestone-cli from a test as a user would: its exit code and output, and a private work
// folder per test process. For the CLI test programs that are written after it (the older ones
// keep their own copies).
#pragma once

#include <array>
#include <cstdio>
#include <filesystem>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

namespace lodestone::test {

struct CliRun {
  int exit_code = -1;
  std::string out;  // stdout and stderr together
};

// Any shell command line (stderr merged), for the other tools a test reads the CLI's files with.
inline CliRun run_shell(const std::string& command) {
  const std::string cmd = command + " 2>&1";
  CliRun r;
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return r;
  std::array<char, 4096> buf{};
  size_t n = 0;
  while ((n = fread(buf.data(), 1, buf.size(), p)) > 0) r.out.append(buf.data(), n);
  const int status = pclose(p);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

inline CliRun run_cli(const std::string& args) { return run_shell(std::string(LODESTONE_CLI) + " " + args); }

inline const std::filesystem::path& cli_work_dir() {
  static const std::filesystem::path dir = [] {
    auto d = std::filesystem::temp_directory_path() / ("lodestone-cli-test-" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    return d;
  }();
  return dir;
}

}  // namespace lodestone::test
