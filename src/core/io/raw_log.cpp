// Raw log reading and writing. Parsing is line by line with no quoting (the writer never needs it),
// so a damaged line costs only itself; shortest-form std::to_chars keeps replays bit-exact.
#include "io/raw_log.h"

#include <array>
#include <charconv>
#include <cmath>
#include <optional>

#include "io/csv_reader.h"
#include "io/file_access.h"
#include "io/io_error.h"

namespace lodestone {

namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

std::vector<std::string_view> split(std::string_view line, char delimiter) {
  std::vector<std::string_view> out;
  std::size_t start = 0;
  for (;;) {
    const std::size_t pos = line.find(delimiter, start);
    out.push_back(trim(line.substr(start, pos == std::string_view::npos ? std::string_view::npos : pos - start)));
    if (pos == std::string_view::npos) break;
    start = pos + 1;
  }
  return out;
}

struct Columns {
  std::size_t width = 0;
  std::size_t t = 0, mx = 0, my = 0, mz = 0;
  std::optional<std::array<std::size_t, 3>> accel, gyro;
};

std::optional<std::size_t> find(const std::vector<std::string_view>& names, std::string_view name) {
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) return i;
  return std::nullopt;
}

// All-or-nothing optional group, as in walk_csv.
std::optional<std::array<std::size_t, 3>> group(const std::vector<std::string_view>& names, const char* a,
                                                const char* b, const char* c, const std::string& where) {
  const auto x = find(names, a), y = find(names, b), z = find(names, c);
  if (!x && !y && !z) return std::nullopt;
  if (!x || !y || !z)
    throw IoError(IoError::Kind::BadFormat, where + ": columns " + a + "," + b + "," + c + " must come together");
  return std::array<std::size_t, 3>{*x, *y, *z};
}

Columns parse_columns(std::string_view line, char delimiter, const std::string& where) {
  const auto names = split(line, delimiter);
  Columns c;
  c.width = names.size();
  const auto need = [&](const char* name) {
    const auto i = find(names, name);
    if (!i)
      throw IoError(IoError::Kind::BadFormat,
                    where + ": no column '" + name + "' (a raw log needs t,mx,my,mz[,ax,ay,az])");
    return *i;
  };
  c.t = need("t");
  c.mx = need("mx");
  c.my = need("my");
  c.mz = need("mz");
  c.accel = group(names, "ax", "ay", "az", where);
  c.gyro = group(names, "gx", "gy", "gz", where);
  return c;
}

// A sample from one data line, or the reason it is unusable.
std::optional<RawSample> parse_row(const std::vector<std::string_view>& f, const Columns& c,
                                   const RawLogReadOptions& o, std::string& reason, bool& non_finite) {
  if (f.size() != c.width) {
    reason = std::to_string(f.size()) + " fields where the header has " + std::to_string(c.width);
    return std::nullopt;
  }
  const auto num = [&](std::size_t i, double& v) {
    const auto p = parse_number(f[i]);
    if (!p) {
      reason = "'" + std::string(f[i]) + "' is not a number";
      return false;
    }
    if (!std::isfinite(*p)) {
      reason = "non-finite value '" + std::string(f[i]) + "'";
      non_finite = true;
      return false;
    }
    v = *p;
    return true;
  };
  RawSample s;
  if (!num(c.t, s.t) || !num(c.mx, s.mag.x()) || !num(c.my, s.mag.y()) || !num(c.mz, s.mag.z())) return std::nullopt;
  if (s.mag.norm() > o.max_field_ut) {
    reason = "field " + std::to_string(s.mag.norm()) + " uT is beyond any magnetometer (wrong unit?)";
    return std::nullopt;
  }
  const auto vec = [&](const std::array<std::size_t, 3>& cols, std::optional<Vec3>& out) {
    if (f[cols[0]].empty() && f[cols[1]].empty() && f[cols[2]].empty()) return true;  // not measured
    Vec3 v;
    if (!num(cols[0], v.x()) || !num(cols[1], v.y()) || !num(cols[2], v.z())) return false;
    out = v;
    return true;
  };
  if (c.accel && !vec(*c.accel, s.accel)) return std::nullopt;
  if (c.gyro && !vec(*c.gyro, s.gyro)) return std::nullopt;
  return s;
}

void append_number(std::string& out, double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, r.ptr);
}

}  // namespace

bool looks_like_raw_log(std::string_view text) {
  if (text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);
  return text.substr(0, kRawLogMagic.size()) == kRawLogMagic;
}

RawLog parse_raw_log(std::string_view text, const std::string& source_name, const RawLogReadOptions& options) {
  if (text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);
  RawLog log;
  const bool raw = looks_like_raw_log(text);
  log.header.version = raw ? -1 : 0;
  std::optional<Columns> columns;
  char delimiter = ',';
  double last_t = -INFINITY;
  std::size_t line_no = 0, pos = 0;
  while (pos < text.size()) {
    const std::size_t end = text.find('\n', pos);
    const bool terminated = end != std::string_view::npos;
    const std::string_view line = trim(text.substr(pos, terminated ? end - pos : std::string_view::npos));
    pos = terminated ? end + 1 : text.size();
    ++line_no;
    const std::string where = source_name + ":" + std::to_string(line_no);
    if (line.empty()) continue;
    if (line.front() == '#') {
      if (columns) continue;  // a comment among the data
      if (line_no == 1 && raw) {
        const std::string_view version = trim(line.substr(kRawLogMagic.size()));
        const auto v = parse_number(version);
        if (!v || *v < 1 || *v != std::floor(*v))
          throw IoError(IoError::Kind::BadFormat, where + ": unreadable raw-log version");
        // Named as written: a version beyond int (a damaged line) must not be converted to one.
        if (*v > kRawLogVersion)
          throw IoError(IoError::Kind::NewerVersion, where + ": raw log version " + std::string(version) +
                                                         " is newer than this Lodestone reads (" +
                                                         std::to_string(kRawLogVersion) + ")");
        log.header.version = static_cast<int>(*v);
        continue;
      }
      const std::string_view body = trim(line.substr(1));
      const std::size_t colon = body.find(':');
      if (colon == std::string_view::npos) continue;  // a free comment
      const std::string key(trim(body.substr(0, colon)));
      const std::string value(trim(body.substr(colon + 1)));
      if (key == "source") log.header.source = value;
      else if (key == "protocol") log.header.protocol = value;
      else log.header.extra.emplace_back(key, value);
      continue;
    }
    if (!columns) {
      delimiter = detect_delimiter(line);
      columns = parse_columns(line, delimiter, where);
      continue;
    }
    if (!terminated && raw) {  // the writer ends every line: this one was cut off
      log.truncated_tail = true;
      break;
    }
    std::string reason;
    bool non_finite = false;
    auto sample = parse_row(split(line, delimiter), *columns, options, reason, non_finite);
    if (sample && sample->t < last_t) {
      reason = "time goes backwards";
      sample.reset();
    }
    if (!sample) {
      if (options.strict) throw IoError(IoError::Kind::BadFormat, where + ": " + reason);
      log.bad_lines.push_back({line_no, reason, non_finite});
      continue;
    }
    last_t = sample->t;
    log.samples.push_back(std::move(*sample));
  }
  if (!columns)
    throw IoError(IoError::Kind::BadFormat, source_name + ": no column line (a raw log needs t,mx,my,mz[,ax,ay,az])");
  return log;
}

RawLog read_raw_log(const std::filesystem::path& path, const RawLogReadOptions& options) {
  return parse_raw_log(read_text_file(path), display_path(path), options);
}

std::string format_raw_log_line(const RawSample& s) {
  std::string line;
  line.reserve(96);
  append_number(line, s.t);
  for (int k = 0; k < 3; ++k) {
    line += ',';
    append_number(line, s.mag[k]);
  }
  for (int k = 0; k < 3; ++k) {
    line += ',';
    if (s.accel) append_number(line, (*s.accel)[k]);
  }
  return line;
}

RawLogWriter::RawLogWriter(const std::filesystem::path& path, const RawLogHeader& header) : path_(path) {
  require_parent_folder(path);
  file_ = std::fopen(path.c_str(), "wb");
  if (!file_) throw IoError(IoError::Kind::Write, display_path(path) + ": cannot create the log file");
  std::string head = std::string(kRawLogMagic) + " " + std::to_string(kRawLogVersion) + "\n";
  const auto meta = [&](const std::string& key, const std::string& value) {
    std::string v = value;
    for (char& ch : v)
      if (ch == '\n' || ch == '\r') ch = ' ';  // one line per entry
    head += "# " + key + ": " + v + "\n";
  };
  meta("source", header.source);
  if (!header.protocol.empty()) meta("protocol", header.protocol);
  for (const auto& [k, v] : header.extra) meta(k, v);
  head += "t,mx,my,mz,ax,ay,az\n";
  if (std::fwrite(head.data(), 1, head.size(), file_) != head.size()) {
    std::fclose(file_);
    file_ = nullptr;
    throw IoError(IoError::Kind::Write, display_path(path) + ": cannot write the log header");
  }
  flush();
}

RawLogWriter::~RawLogWriter() {
  if (file_) std::fclose(file_);  // no throw from a destructor; close() reports errors
}

void RawLogWriter::write(const RawSample& sample) {
  if (!file_) throw IoError(IoError::Kind::Write, display_path(path_) + ": the log is closed");
  std::string line = format_raw_log_line(sample);
  line += '\n';
  if (std::fwrite(line.data(), 1, line.size(), file_) != line.size())
    throw IoError(IoError::Kind::Write, display_path(path_) + ": cannot write (disk full?)");
  ++written_;
}

void RawLogWriter::flush() {
  if (file_ && std::fflush(file_) != 0)
    throw IoError(IoError::Kind::Write, display_path(path_) + ": cannot write (disk full?)");
}

void RawLogWriter::close() {
  if (!file_) return;
  const bool ok = std::fflush(file_) == 0;
  const bool closed = std::fclose(file_) == 0;
  file_ = nullptr;
  if (!ok || !closed) throw IoError(IoError::Kind::Write, display_path(path_) + ": cannot finish the log file");
}

}  // namespace lodestone
