// Data safety of the project file during a survey: WAL while open, one writer at a time (and no
// stale lock after a crash), refused files left untouched, and a recording process killed with
// SIGKILL in the middle of a long survey loses nothing it had committed and half-writes nothing.
#include <gtest/gtest.h>

#include <csignal>
#include <cstdio>
#include <filesystem>
#include <string>
#include <utility>

#include <sqlite3.h>
#include <sys/wait.h>
#include <unistd.h>

#include "../io/io_test_util.h"
#include "io/project_file.h"

using namespace lodestone;
using lodestone::test::TempDir;
namespace fs = std::filesystem;

namespace {

Project one_site() {
  Project p;
  p.name = "Safety";
  SiteData sd;
  sd.site.name = "Lab";
  sd.site.rooms = {{"Lab", {{0, 0}, {4, 0}, {4, 3}, {0, 3}}}};
  p.sites.push_back(sd);
  return p;
}

Fingerprint capture(double x, int n) {
  Fingerprint fp;
  fp.position = {x, 0.5};
  for (int i = 0; i < n; ++i) {
    RawSample s;
    s.t = i * 0.1;
    s.mag = Vec3(x, i, 40);
    fp.samples.push_back(s);
  }
  summarize_samples(fp);
  return fp;
}

std::string journal_mode(const fs::path& file) {
  sqlite3* db = nullptr;
  std::string mode;
  sqlite3_stmt* st = nullptr;
  if (sqlite3_open_v2(file.c_str(), &db, SQLITE_OPEN_READONLY, nullptr) == SQLITE_OK &&
      sqlite3_prepare_v2(db, "PRAGMA journal_mode", -1, &st, nullptr) == SQLITE_OK && sqlite3_step(st) == SQLITE_ROW)
    mode = reinterpret_cast<const char*>(sqlite3_column_text(st, 0));
  sqlite3_finalize(st);
  sqlite3_close(db);
  return mode;
}

}  // namespace

TEST(ProjectFileSafety, WalWhileOpenOneSelfContainedFileWhenClosed) {
  TempDir dir;
  const fs::path file = dir / "p.lodestone";
  save_project(one_site(), file);
  {
    ProjectFile f = ProjectFile::open(file);
    Fingerprint fp = capture(0.5, 200);
    f.add_fingerprint("Lab", fp);
    EXPECT_TRUE(fs::exists(dir / "p.lodestone-wal"));   // the cell went into the log, not a rewrite
    EXPECT_TRUE(fs::exists(dir / "p.lodestone-lock"));
    EXPECT_EQ(journal_mode(file), "wal");
  }
  for (const char* suffix : {"-wal", "-shm", "-journal", "-lock"})
    EXPECT_FALSE(fs::exists(dir / (std::string("p.lodestone") + suffix))) << suffix;
  EXPECT_EQ(load_project(file).sites[0].fingerprints.size(), 1u);
}

// Runs the helper's "--open FILE" in another process; returns its exit code and stderr.
std::pair<int, std::string> open_elsewhere(const fs::path& file) {
  int err[2];
  if (::pipe(err) != 0) return {-1, ""};
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::dup2(err[1], STDERR_FILENO);
    ::close(err[0]);
    ::close(err[1]);
    ::execl(LODESTONE_RECORDER_HELPER, LODESTONE_RECORDER_HELPER, "--open", file.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  ::close(err[1]);
  std::string text;
  char buf[256];
  for (ssize_t n; (n = ::read(err[0], buf, sizeof buf)) > 0;) text.append(buf, static_cast<size_t>(n));
  ::close(err[0]);
  int status = 0;
  ::waitpid(pid, &status, 0);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, text};
}

TEST(ProjectFileSafety, AnotherProcessIsRefusedWithAClearMessage) {
  TempDir dir;
  const fs::path file = dir / "p.lodestone";
  save_project(one_site(), file);
  EXPECT_EQ(open_elsewhere(file).first, 0);  // free: another process may open it
  {
    ProjectFile first = ProjectFile::open(file);
    const auto [code, msg] = open_elsewhere(file);
    EXPECT_EQ(code, 3) << msg;
    EXPECT_NE(msg.find("p.lodestone"), std::string::npos) << msg;
    EXPECT_NE(msg.find("open in another Lodestone window"), std::string::npos) << msg;
    EXPECT_NE(msg.find("process " + std::to_string(::getpid())), std::string::npos) << msg;
    // Within this process a second handle shares the lock (a page reading what the survey wrote)...
    EXPECT_EQ(ProjectFile::open(file).load().sites.size(), 1u);
    // ...but replacing the open file (Save As over it, an import) is refused even here.
    EXPECT_THROW(save_project(one_site(), file), ProjectInUseError);
    EXPECT_EQ(open_elsewhere(file).first, 3);  // the shared handle's close kept the lock
    EXPECT_EQ(first.load().sites.size(), 1u);
  }
  EXPECT_EQ(open_elsewhere(file).first, 0);  // closed: free again
}

TEST(ProjectFileSafety, RefusedFilesAreNotModified) {
  TempDir dir;
  const fs::path newer = dir / "newer.lodestone";
  save_project(one_site(), newer);
  {
    sqlite3* db = nullptr;
    ASSERT_EQ(sqlite3_open(newer.c_str(), &db), SQLITE_OK);
    sqlite3_exec(db, "UPDATE meta SET value = '9' WHERE key IN ('schema_version', 'min_reader_version');", nullptr,
                 nullptr, nullptr);
    sqlite3_close(db);
  }
  const fs::path cut = dir / "cut.lodestone";
  {
    Project big = one_site();
    for (int i = 0; i < 30; ++i) big.sites[0].fingerprints.push_back(capture(i, 100));
    save_project(big, cut);
    const std::string bytes = test::read_file(cut);
    test::write_file(cut, bytes.substr(0, bytes.size() / 2));
  }
  const fs::path garbage = dir / "garbage.lodestone";
  test::write_file(garbage, std::string(5000, 'x'));
  for (const fs::path& f : {newer, cut, garbage}) {
    const std::string before = test::read_file(f);
    EXPECT_THROW(ProjectFile::open(f).load(), IoError) << f;
    EXPECT_EQ(test::read_file(f), before) << f << " was modified";
    EXPECT_EQ(journal_mode(f) == "wal", false) << f;
    for (const char* suffix : {"-wal", "-shm", "-lock"}) {
      fs::path side = f;
      side += suffix;
      EXPECT_FALSE(fs::exists(side)) << side;
    }
  }
}

TEST(ProjectFileSafety, SigkillMidSurveyKeepsEveryCommittedCellWhole) {
  TempDir dir;
  const fs::path file = dir / "survey.lodestone";
  constexpr int kCells = 400, kSamples = 2000, kKillAfter = 25;
  int out[2];
  ASSERT_EQ(::pipe(out), 0);
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    ::dup2(out[1], STDOUT_FILENO);
    ::close(out[0]);
    ::close(out[1]);
    const std::string cells = std::to_string(kCells), samples = std::to_string(kSamples);
    ::execl(LODESTONE_RECORDER_HELPER, LODESTONE_RECORDER_HELPER, file.c_str(), cells.c_str(), samples.c_str(),
            static_cast<char*>(nullptr));
    ::_exit(127);
  }
  ::close(out[1]);
  FILE* lines = ::fdopen(out[0], "r");
  ASSERT_NE(lines, nullptr);
  int committed = 0;
  char buf[64];
  while (committed < kKillAfter && std::fgets(buf, sizeof buf, lines)) std::sscanf(buf, "committed %d", &committed);
  ASSERT_EQ(committed, kKillAfter) << "the helper stopped early";
  ::kill(pid, SIGKILL);  // the helper is in the middle of the next cells' writes
  int status = 0;
  ::waitpid(pid, &status, 0);
  while (std::fgets(buf, sizeof buf, lines)) std::sscanf(buf, "committed %d", &committed);  // lines already sent
  std::fclose(lines);
  ASSERT_TRUE(WIFSIGNALED(status));
  ASSERT_LT(committed, kCells) << "the helper finished before the kill: make the survey longer";
  EXPECT_TRUE(fs::exists(dir / "survey.lodestone-wal"));  // the crash left the log to replay

  // The killed process's lock is gone with it: the file opens at once.
  const Project p = ProjectFile::open(file).load();
  ASSERT_EQ(p.sites.size(), 1u);
  const auto& fps = p.sites[0].fingerprints;
  EXPECT_GE(static_cast<int>(fps.size()), committed);      // every reported commit is there
  EXPECT_LE(static_cast<int>(fps.size()), committed + 1);  // at most the one whose report was lost
  for (size_t k = 0; k < fps.size(); ++k) {
    const Fingerprint& fp = fps[k];
    ASSERT_EQ(fp.sample_count, kSamples) << "cell " << k;
    ASSERT_EQ(fp.samples.size(), static_cast<size_t>(kSamples)) << "cell " << k;
    EXPECT_EQ(fp.note, "cell " + std::to_string(k));
    EXPECT_DOUBLE_EQ(fp.samples.front().mag.x(), static_cast<double>(k));
    EXPECT_DOUBLE_EQ(fp.samples.back().mag.x(), static_cast<double>(k));
    EXPECT_DOUBLE_EQ(fp.samples.back().mag.y(), kSamples - 1.0);
    EXPECT_NEAR(value(fp.mean, Component::Xs), static_cast<double>(k), 1e-9);
  }
}
