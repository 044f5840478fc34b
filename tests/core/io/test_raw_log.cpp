// The raw log format: exact round trip, the header, a file cut off by a crash, bad lines reported by
// number (or thrown when strict), the plain calibration CSV, and versions from the future.
#include <gtest/gtest.h>

#include <cmath>

#include "io/raw_log.h"
#include "io_test_util.h"

namespace lodestone {
namespace {

using test::expect_io_error;
using test::TempDir;

std::vector<RawSample> some_samples() {
  std::vector<RawSample> v;
  for (int i = 0; i < 50; ++i) {
    RawSample s;
    s.t = 0.01 * i + 1.0 / 3.0;
    s.mag = Vec3(21.3 + std::sin(i) / 7.0, -4.5 * std::cos(i), -40.0 + 1e-9 * i);
    if (i % 3 != 0) s.accel = Vec3(0.1 * i, -0.2, 9.80665 + 1.0 / (i + 1));
    v.push_back(s);
  }
  return v;
}

TEST(RawLog, RoundTripIsBitExactWithHeader) {
  TempDir dir;
  RawLogHeader h;
  h.source = "serial:/dev/ttyUSB0?baud=115200&protocol=motioncal";
  h.protocol = "motioncal";
  h.extra.emplace_back("started", "2026-12-13T04:00:00Z");
  const auto samples = some_samples();
  {
    RawLogWriter w(dir / "a.log", h);
    for (const auto& s : samples) w.write(s);
    w.close();
    EXPECT_EQ(w.written(), samples.size());
  }
  const RawLog log = read_raw_log(dir / "a.log");
  EXPECT_EQ(log.header.version, kRawLogVersion);
  EXPECT_EQ(log.header.source, h.source);
  EXPECT_EQ(log.header.protocol, "motioncal");
  ASSERT_EQ(log.header.extra.size(), 1u);
  EXPECT_EQ(log.header.extra[0].second, "2026-12-13T04:00:00Z");
  EXPECT_TRUE(log.bad_lines.empty());
  EXPECT_FALSE(log.truncated_tail);
  ASSERT_EQ(log.samples.size(), samples.size());
  for (std::size_t i = 0; i < samples.size(); ++i) {
    EXPECT_EQ(log.samples[i].t, samples[i].t);
    EXPECT_EQ(log.samples[i].mag, samples[i].mag);  // exact: shortest round-trip formatting
    ASSERT_EQ(log.samples[i].accel.has_value(), samples[i].accel.has_value()) << i;
    if (samples[i].accel) {
      EXPECT_EQ(*log.samples[i].accel, *samples[i].accel);
    }
  }
}

TEST(RawLog, FlushedLinesSurviveWithoutClose) {
  TempDir dir;
  RawLogWriter w(dir / "b.log", {});
  const auto samples = some_samples();
  for (int i = 0; i < 10; ++i) w.write(samples[static_cast<std::size_t>(i)]);
  w.flush();  // what a crash after this point leaves on disk
  EXPECT_EQ(read_raw_log(dir / "b.log").samples.size(), 10u);
}

TEST(RawLog, TruncatedLastLineIsDroppedAndFlagged) {
  const std::string text =
      "# lodestone-raw-log 1\n# source: sim:demo\nt,mx,my,mz,ax,ay,az\n"
      "0,1,2,3,,,\n0.1,1.5,2.5,3.5,0,0,9.8\n0.2,1.2,2.";  // the crash cut "2.75,..." short
  const RawLog log = parse_raw_log(text, "cut.log");
  EXPECT_TRUE(log.truncated_tail);
  EXPECT_TRUE(log.bad_lines.empty());
  ASSERT_EQ(log.samples.size(), 2u);
  EXPECT_FALSE(log.samples[0].accel.has_value());
  EXPECT_DOUBLE_EQ(log.samples[1].accel->z(), 9.8);
  // Strict reading does not treat the cut line as an error either.
  RawLogReadOptions strict;
  strict.strict = true;
  EXPECT_EQ(parse_raw_log(text, "cut.log", strict).samples.size(), 2u);
}

TEST(RawLog, BadLinesAreSkippedAndReportedByNumber) {
  const std::string text =
      "# lodestone-raw-log 1\r\nt,mx,my,mz,ax,ay,az\r\n"
      "0,1,2,3,,,\r\n"
      "0.1,x,2,3,,,\r\n"          // line 4: not a number
      "0.2,nan,2,3,,,\r\n"        // line 5: non-finite
      "0.3,1,2\r\n"               // line 6: field count
      "0.4,1,2,3,1,,\r\n"         // line 7: half an accelerometer
      "0.5,9000,0,0,,,\r\n"       // line 8: absurd field
      "-0.1,1,2,3,,,\r\n"         // line 9: time goes backwards
      "# a comment among the data\r\n"
      "0.6,1,2,3,,,\r\n";
  const RawLog log = parse_raw_log(text, "bad.log");
  ASSERT_EQ(log.samples.size(), 2u);
  ASSERT_EQ(log.bad_lines.size(), 6u);
  const std::size_t lines[] = {4, 5, 6, 7, 8, 9};
  for (std::size_t i = 0; i < 6; ++i) EXPECT_EQ(log.bad_lines[i].line, lines[i]) << log.bad_lines[i].reason;
  EXPECT_NE(log.bad_lines[0].reason.find("not a number"), std::string::npos);
  EXPECT_NE(log.bad_lines[5].reason.find("backwards"), std::string::npos);
  RawLogReadOptions strict;
  strict.strict = true;
  expect_io_error([&] { parse_raw_log(text, "bad.log", strict); }, IoError::Kind::BadFormat, "bad.log:4:");
}

TEST(RawLog, ReadsThePlainCalibrationCsv) {
  // What `calibrate` always took: a header row and t,mx,my,mz[,ax,ay,az] in any order.
  const RawLog log = parse_raw_log("mz;my;mx;t\n3;2;1;0\n6;5;4;0.1", "plain.csv");
  EXPECT_EQ(log.header.version, 0);
  EXPECT_FALSE(log.truncated_tail);  // a plain CSV's last line may lack its line end
  ASSERT_EQ(log.samples.size(), 2u);
  EXPECT_EQ(log.samples[1].mag, Vec3(4, 5, 6));
}

TEST(RawLog, RejectsUnusableHeaders) {
  expect_io_error([] { parse_raw_log("t,mx,my\n0,1,2\n", "x.csv"); }, IoError::Kind::BadFormat, "no column 'mz'");
  expect_io_error([] { parse_raw_log("t,mx,my,mz,ax\n", "x.csv"); }, IoError::Kind::BadFormat, "must come together");
  expect_io_error([] { parse_raw_log("# lodestone-raw-log 2\nt,mx,my,mz\n", "new.log"); },
                  IoError::Kind::NewerVersion, "newer");
  expect_io_error([] { parse_raw_log("# lodestone-raw-log 1\n", "empty.log"); }, IoError::Kind::BadFormat,
                  "no column line");
  expect_io_error([] { read_raw_log("/nonexistent/dir/x.log"); }, IoError::Kind::NotFound);
}

// Found by fuzz_raw_log: a version beyond int was converted to int for the message (undefined
// behaviour, UBSan: "outside the range of representable values of type 'int'").
TEST(RawLog, NamesAVersionBeyondIntAsWritten) {
  expect_io_error([] { parse_raw_log("# lodestone-raw-log 5986688576525661293\nt,mx,my,mz\n0,1,2,3\n", "big.log"); },
                  IoError::Kind::NewerVersion, "big.log:1: raw log version 5986688576525661293 is newer");
  expect_io_error([] { parse_raw_log("# lodestone-raw-log inf\nt,mx,my,mz\n", "inf.log"); },
                  IoError::Kind::NewerVersion, "version inf is newer");
}

TEST(RawLog, WriterRefusesAMissingFolder) {
  expect_io_error([] { RawLogWriter w("/nonexistent-lodestone-dir/x.log", {}); }, IoError::Kind::Write);
}

}  // namespace
}  // namespace lodestone
