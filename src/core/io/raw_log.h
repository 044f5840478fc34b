// Lodestone's raw log: what `lodestone-cli record` and the Sensor page write while a source streams,
// and what replay and `calibrate` read back. A small text format a surveyor can open in any editor:
//
//   # lodestone-raw-log 1
//   # source: serial:/dev/ttyUSB0?baud=115200
//   # protocol: motioncal
//   t,mx,my,mz,ax,ay,az
//   0.012,21.3,-4.5,-40.1,0.02,-0.11,9.79
//   0.022,21.4,-4.4,-40.0,,,
//
// t in seconds (source clock), magnetometer in uT, accelerometer in m/s^2 (empty when the device
// has none). Numbers are written in their shortest exact form, so a replay gives the very values
// that were recorded. Metadata lines (`# key: value`) come before the column line.
//
// The reader also takes the plain calibration CSV (`t,mx,my,mz[,ax,ay,az]` header, no metadata),
// optional gx,gy,gz columns (rad/s), and a file cut off by a crash: an unterminated last line of a
// raw log is dropped and flagged, never misread. Other bad lines are reported with their number.
#pragma once

#include <cstddef>
#include <cstdio>
#include <filesystem>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "field/raw_sample.h"

namespace lodestone {

inline constexpr std::string_view kRawLogMagic = "# lodestone-raw-log";
inline constexpr int kRawLogVersion = 1;

struct RawLogHeader {
  int version = kRawLogVersion;  // 0 for a plain CSV without the magic line
  std::string source;            // source URI or id
  std::string protocol;          // protocol key, empty when not a parsed stream
  std::vector<std::pair<std::string, std::string>> extra;  // other `# key: value` lines, in order
};

struct RawLogBadLine {
  std::size_t line = 0;  // 1-based
  std::string reason;
  bool non_finite = false;  // a NaN/inf value (a failed sensor read), which some callers may drop
};

struct RawLog {
  RawLogHeader header;
  std::vector<RawSample> samples;
  std::vector<RawLogBadLine> bad_lines;  // skipped lines (non-strict reads)
  bool truncated_tail = false;           // the last line had no line end and was dropped
};

struct RawLogReadOptions {
  // Throw IoError BadFormat at the first bad line instead of skipping and reporting it. A
  // truncated last line of a raw log is never an error: it is what a crash leaves behind.
  bool strict = false;
  double max_field_ut = 5000.0;  // above any magnetometer's range: a unit mix-up
};

// Throws IoError: NotFound, or BadFormat for a missing or unusable header (no t/mx/my/mz column,
// a newer format version) and, when strict, for a bad line ("<file>:<line>: <reason>").
RawLog parse_raw_log(std::string_view text, const std::string& source_name, const RawLogReadOptions& options = {});
RawLog read_raw_log(const std::filesystem::path& path, const RawLogReadOptions& options = {});
// True when the text starts with the raw-log magic line (after an optional UTF-8 BOM).
bool looks_like_raw_log(std::string_view text);

// Appends samples to a new raw log. Lines go through a small buffer; flush() hands them to the
// operating system, so after a flush a crash of this process loses nothing.
class RawLogWriter {
 public:
  // Creates (truncates) the file and writes the header; IoError Write on failure.
  RawLogWriter(const std::filesystem::path& path, const RawLogHeader& header);
  ~RawLogWriter();
  RawLogWriter(const RawLogWriter&) = delete;
  RawLogWriter& operator=(const RawLogWriter&) = delete;

  void write(const RawSample& sample);  // IoError Write when the disk refuses
  void flush();                         // IoError Write when the disk refuses
  void close();                         // flushes; idempotent
  std::size_t written() const { return written_; }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
  std::FILE* file_ = nullptr;
  std::size_t written_ = 0;
};

// One sample as a data line without the line end (shared by the writer and tests).
std::string format_raw_log_line(const RawSample& sample);

}  // namespace lodestone
