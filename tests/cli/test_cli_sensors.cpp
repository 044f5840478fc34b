// lodestone-cli record and sensor-test end to end: the simulator's numbers against its known field
// and noise, record -> replay -> identical statistics, calibrate reading what record wrote, a
// serial source fed through a socat pseudo-terminal pair, and clear failures (no samples, bad URI).
#include <gtest/gtest.h>

#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include "io/json_reader.h"
#include "io/raw_log.h"
#include "sim/demo_site.h"

extern char** environ;

namespace fs = std::filesystem;
using lodestone::JsonValue;

namespace {

struct CliRun {
  int exit_code = -1;
  std::string out;  // stdout (and stderr when asked)
};

CliRun cli(const std::string& args, bool with_stderr = true) {
  const std::string cmd = std::string(LODESTONE_CLI) + " " + args + (with_stderr ? " 2>&1" : " 2>/dev/null");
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

fs::path work_dir() {
  static const fs::path dir = [] {
    fs::path d = fs::temp_directory_path() / ("lodestone-cli-sensors-" + std::to_string(::getpid()));
    fs::create_directories(d);
    return d;
  }();
  return dir;
}

std::array<double, 3> triple(const JsonValue& v, const char* key) {
  std::array<double, 3> out{NAN, NAN, NAN};
  const JsonValue* a = v.find(key);
  EXPECT_TRUE(a && a->array() && a->array()->size() == 3) << key;
  if (!a || !a->array() || a->array()->size() != 3) return out;
  for (std::size_t k = 0; k < 3; ++k) out[k] = (*a->array())[k].number().value_or(NAN);
  return out;
}

double number(const JsonValue& v, const char* key) {
  const JsonValue* m = v.find(key);
  EXPECT_TRUE(m && m->number()) << key;
  return m && m->number() ? *m->number() : NAN;
}

void expect_sensor_test_keys(const JsonValue& v) {
  for (const char* k : {"samples", "rate_hz", "mean_ut", "sd_ut", "f_mean_ut", "f_sd_ut", "parse_errors",
                        "parse_errors_by_reason", "gaps", "dropped"})
    EXPECT_NE(v.find(k), nullptr) << "missing key " << k;
}

}  // namespace

TEST(CliSensors, SensorTestOnTheSimulatorMatchesItsFieldAndNoise) {
  const CliRun r = cli("sensor-test --source 'sim:demo?rate=500' --samples 600 --json", false);
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const JsonValue v = lodestone::parse_json(r.out, "sensor-test");
  expect_sensor_test_keys(v);
  EXPECT_EQ(number(v, "samples"), 600);
  EXPECT_NEAR(number(v, "rate_hz"), 500.0, 1e-6);  // the simulator's own clock
  EXPECT_EQ(number(v, "parse_errors"), 0);
  // Standing at the origin, facing +y: X' = x, Y' = y, Z' = up of the demo field.
  const lodestone::Vec3 field = lodestone::DemoField(1).field_at({0.0, 0.0});
  const auto mean = triple(v, "mean_ut");
  const auto sd = triple(v, "sd_ut");
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(mean[static_cast<std::size_t>(k)], field[k], 0.1) << k;  // 4 standard errors
    EXPECT_NEAR(sd[static_cast<std::size_t>(k)], 0.5, 0.06) << k;       // paper Table III: ~0.5 uT
  }
  EXPECT_NEAR(number(v, "f_mean_ut"), field.norm(), 0.1);
  EXPECT_NEAR(number(v, "f_sd_ut"), 0.5, 0.06);
}

TEST(CliSensors, RecordThenReplayGivesTheSameStatisticsAndCalibrateReadsIt) {
  const fs::path log = work_dir() / "sim.log";
  const CliRun rec = cli("record --source 'sim:demo?rate=200&offset=10,-5,3' -o " + log.string() + " --seconds 1 --quiet");
  ASSERT_EQ(rec.exit_code, 0) << rec.out;
  EXPECT_NE(rec.out.find("Recorded"), std::string::npos) << rec.out;
  const lodestone::RawLog raw = lodestone::read_raw_log(log);
  EXPECT_EQ(raw.header.source, "sim:demo?rate=200&offset=10,-5,3");
  const std::size_t n = raw.samples.size();
  EXPECT_GT(n, 100u);
  EXPECT_LT(n, 320u);
  double mean_x = 0;
  for (const auto& s : raw.samples) mean_x += s.mag.x() / static_cast<double>(n);

  const CliRun rep = cli("sensor-test --source 'replay:" + log.string() + "?speed=0' --samples " + std::to_string(n) +
                             " --json",
                         false);
  ASSERT_EQ(rep.exit_code, 0) << rep.out;
  const JsonValue v = lodestone::parse_json(rep.out, "replay");
  EXPECT_EQ(number(v, "samples"), static_cast<double>(n));
  EXPECT_NEAR(triple(v, "mean_ut")[0], mean_x, 1e-9);
  EXPECT_NEAR(number(v, "rate_hz"), 200.0, 1e-6);  // the recorded sample clock, replayed at once

  const CliRun cal = cli("calibrate " + log.string() + " --json", false);
  ASSERT_EQ(cal.exit_code, 0) << cal.out;
  EXPECT_EQ(number(lodestone::parse_json(cal.out, "calibrate"), "samples"), static_cast<double>(n));
}

TEST(CliSensors, ClearFailures) {
  const CliRun bad = cli("sensor-test --source 'serial:/dev/ttyUSB0?baud=fast' --samples 10");
  EXPECT_EQ(bad.exit_code, 2) << bad.out;
  EXPECT_NE(bad.out.find("baud"), std::string::npos) << bad.out;
  const CliRun open = cli("sensor-test --source serial:/dev/null --samples 10");
  EXPECT_EQ(open.exit_code, 1) << open.out;
  EXPECT_NE(open.out.find("/dev/null"), std::string::npos) << open.out;
  const CliRun missing = cli("record --source 'replay:/nonexistent/x.log' -o " + (work_dir() / "x.log").string());
  EXPECT_EQ(missing.exit_code, 1) << missing.out;
  EXPECT_NE(missing.out.find("/nonexistent/x.log"), std::string::npos) << missing.out;
  const CliRun folder = cli("record --source sim:demo -o /nonexistent-lodestone/x.log --seconds 1");
  EXPECT_EQ(folder.exit_code, 1) << folder.out;
  EXPECT_NE(folder.out.find("/nonexistent-lodestone"), std::string::npos) << folder.out;
}

// A socat pty pair for the CLI: the test writes MotionCal lines into one end, the CLI reads the other.
class SocatCli : public ::testing::Test {
 protected:
  void SetUp() override {
    if (std::system("command -v socat > /dev/null 2>&1") != 0) GTEST_SKIP() << "socat is not installed";
    dir_ = work_dir() / ("pty-" + std::to_string(counter_++));
    fs::create_directories(dir_);
    const std::string a = "pty,raw,echo=0,link=" + (dir_ / "dev").string();
    const std::string b = "pty,raw,echo=0,link=" + (dir_ / "host").string();
    const char* argv[] = {"socat", a.c_str(), b.c_str(), nullptr};
    ASSERT_EQ(posix_spawnp(&pid_, "socat", nullptr, nullptr, const_cast<char* const*>(argv), environ), 0);
    for (int i = 0; i < 500 && !(fs::exists(dir_ / "dev") && fs::exists(dir_ / "host")); ++i)
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    ASSERT_TRUE(fs::exists(dir_ / "host")) << "socat made no links";
  }
  void TearDown() override {
    stop_writer();
    if (pid_ > 0) {
      ::kill(pid_, SIGTERM);
      int status = 0;
      ::waitpid(pid_, &status, 0);
    }
  }
  // Writes Raw: lines at about 1 kHz until stopped; non-blocking so stopping never hangs.
  void start_writer() {
    fd_ = ::open((dir_ / "dev").c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK);
    ASSERT_GE(fd_, 0);
    writer_ = std::thread([this] {
      const std::string line = "Raw:0,0,8192,0,0,0,213,-45,-401\r\n";
      while (!stop_) {
        (void)!::write(fd_, line.data(), line.size());  // EAGAIN while nobody reads: dropped, like a UART
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
      }
    });
  }
  void stop_writer() {
    stop_ = true;
    if (writer_.joinable()) writer_.join();
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
  }
  std::string host() const { return (dir_ / "host").string(); }

  static inline int counter_ = 0;
  fs::path dir_;
  pid_t pid_ = -1;
  int fd_ = -1;
  std::atomic<bool> stop_{false};
  std::thread writer_;
};

TEST_F(SocatCli, SensorTestReadsASerialPseudoTerminal) {
  start_writer();
  const CliRun r = cli("sensor-test --source 'serial:" + host() + "?baud=115200&protocol=motioncal' --samples 200 --json",
                       false);
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const JsonValue v = lodestone::parse_json(r.out, "sensor-test");
  expect_sensor_test_keys(v);
  EXPECT_EQ(number(v, "samples"), 200);
  const auto mean = triple(v, "mean_ut");
  EXPECT_NEAR(mean[0], 21.3, 1e-9);
  EXPECT_NEAR(mean[1], -4.5, 1e-9);
  EXPECT_NEAR(mean[2], -40.1, 1e-9);
  EXPECT_NEAR(triple(v, "sd_ut")[0], 0.0, 1e-9);
  EXPECT_LE(number(v, "parse_errors"), 1);  // at most the line cut when the CLI opened the port
  EXPECT_GT(number(v, "rate_hz"), 50.0);
}

TEST_F(SocatCli, RecordFromSerialAndTimeoutWithoutData) {
  const CliRun silent = cli("sensor-test --source 'serial:" + host() + "' --samples 10 --timeout 1");
  EXPECT_EQ(silent.exit_code, 1) << silent.out;
  EXPECT_NE(silent.out.find("no samples"), std::string::npos) << silent.out;

  start_writer();
  const fs::path log = work_dir() / "serial.log";
  const CliRun rec = cli("record --source 'serial:" + host() + "?protocol=motioncal' -o " + log.string() +
                         " --seconds 1 --quiet");
  ASSERT_EQ(rec.exit_code, 0) << rec.out;
  const lodestone::RawLog raw = lodestone::read_raw_log(log);
  EXPECT_EQ(raw.header.protocol, "motioncal");
  EXPECT_GT(raw.samples.size(), 50u);
  EXPECT_TRUE(raw.bad_lines.empty());
  EXPECT_NEAR(raw.samples.back().mag.z(), -40.1, 1e-9);
}
