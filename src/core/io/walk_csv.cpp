// Walk CSV import: column mapping (incl. the Kok-Solin preset), per-row validation with line
// numbers, and positions turned into per-sample poses.
#include "io/walk_csv.h"

#include <charconv>
#include <cmath>
#include <numbers>

#include "io/csv_reader.h"
#include "io/file_access.h"
#include "io/io_error.h"
#include "io/quaternion_range.h"

namespace lodestone {

namespace {

[[noreturn]] void bad(const std::string& what) { throw IoError(IoError::Kind::BadFormat, what); }

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

// Numbers in messages: fixed, few decimals, and locale-independent (Qt sets the C locale from
// the environment, so printf-style formatting could write "1,5" on a German desktop).
std::string fmt(double v, int decimals) {
  char buf[64];
  auto res = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed, decimals);
  // A huge value (1e200 uT, a damaged file) has too many digits for fixed notation; on that
  // failure the buffer holds no number at all, so write the value with an exponent instead.
  if (res.ec != std::errc()) res = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, res.ptr);
}

std::string* column_slot(WalkColumns& c, std::string_view key) {
  struct Entry { std::string_view key; std::string WalkColumns::*member; };
  static const Entry kEntries[] = {
      {"t", &WalkColumns::t},   {"x", &WalkColumns::x},   {"y", &WalkColumns::y},   {"mx", &WalkColumns::mx},
      {"my", &WalkColumns::my}, {"mz", &WalkColumns::mz}, {"ax", &WalkColumns::ax}, {"ay", &WalkColumns::ay},
      {"az", &WalkColumns::az}, {"gx", &WalkColumns::gx}, {"gy", &WalkColumns::gy}, {"gz", &WalkColumns::gz},
      {"qw", &WalkColumns::qw}, {"qx", &WalkColumns::qx}, {"qy", &WalkColumns::qy}, {"qz", &WalkColumns::qz},
      {"room", &WalkColumns::room}};
  for (const Entry& e : kEntries)
    if (e.key == key) return &(c.*e.member);
  return nullptr;
}

}  // namespace

WalkColumns parse_walk_columns(std::string_view spec) {
  WalkColumns cols;
  std::vector<std::string> seen;
  while (!trim(spec).empty()) {
    const std::size_t comma = spec.find(',');
    const std::string_view item = trim(spec.substr(0, comma));
    spec = comma == std::string_view::npos ? std::string_view() : spec.substr(comma + 1);
    if (item.empty()) continue;
    const std::size_t eq = item.find('=');
    if (eq == std::string_view::npos) bad("column map: '" + std::string(item) + "' is not key=column");
    const std::string key(trim(item.substr(0, eq)));
    const std::string_view value = trim(item.substr(eq + 1));
    if (value.empty()) bad("column map: no column name for '" + key + "'");
    for (const std::string& s : seen)
      if (s == key) bad("column map: '" + key + "' is given twice");
    seen.push_back(key);
    if (key == "mount_yaw_deg") {
      const std::optional<double> deg = parse_number(value);
      if (!deg || !std::isfinite(*deg)) bad("column map: mount_yaw_deg must be a number of degrees");
      cols.mount_yaw_deg = *deg;
      continue;
    }
    std::string* slot = column_slot(cols, key);
    if (!slot) {
      bad("column map: unknown key '" + key +
          "' (known: t x y mx my mz ax ay az gx gy gz qw qx qy qz room mount_yaw_deg)");
    }
    *slot = std::string(value);
  }
  return cols;
}

WalkColumns kok_solin_columns() { return parse_walk_columns(kKokSolinColumnSpec); }

bool is_kok_solin_header(const std::vector<std::string>& header) {
  static constexpr std::string_view kNames[] = {"t_s", "tm_s", "x_m", "y_m", "qw", "qx", "qy", "qz",
                                                "mx_uT", "my_uT", "mz_uT"};
  for (std::string_view n : kNames) {
    bool found = false;
    for (const std::string& h : header) found = found || h == n;
    if (!found) return false;
  }
  return true;
}

Walk parse_walk_csv(std::string_view text, const std::string& source, const WalkCsvOptions& options) {
  const CsvTable table = parse_csv(text, source);
  const WalkColumns cols = options.columns ? *options.columns
                           : is_kok_solin_header(table.header) ? kok_solin_columns()
                                                               : WalkColumns{};
  const auto require = [&](const std::string& name, const char* what) {
    const std::optional<std::size_t> c = table.column(name);
    if (!c) {
      bad(source + ": no column '" + name + "' (" + what +
          "); use a column map such as --columns \"t=time,x=x_m,...\" when the header differs");
    }
    return *c;
  };
  // An optional group: all columns present, none present, or an error naming the missing ones.
  const auto group = [&](std::initializer_list<const std::string*> names, const char* what) {
    std::vector<std::size_t> idx;
    std::string missing;
    for (const std::string* n : names) {
      if (const auto c = table.column(*n)) idx.push_back(*c);
      else missing += (missing.empty() ? "'" : ", '") + *n + "'";
    }
    if (!idx.empty() && idx.size() != names.size())
      bad(source + ": " + what + " columns are incomplete (missing " + missing + ")");
    return idx;
  };

  const std::size_t ct = require(cols.t, "time, s"), cx = require(cols.x, "x position, m"),
                    cy = require(cols.y, "y position, m"), cmx = require(cols.mx, "magnetometer x, uT"),
                    cmy = require(cols.my, "magnetometer y, uT"), cmz = require(cols.mz, "magnetometer z, uT");
  const std::vector<std::size_t> ca = group({&cols.ax, &cols.ay, &cols.az}, "accelerometer");
  const std::vector<std::size_t> cg = group({&cols.gx, &cols.gy, &cols.gz}, "gyroscope");
  const std::vector<std::size_t> cq = group({&cols.qw, &cols.qx, &cols.qy, &cols.qz}, "quaternion");
  const std::optional<std::size_t> croom = table.column(cols.room);

  // Reduced to one turn first (exact, and a no-op within one): a huge angle would overflow to inf
  // on the way to radians and make every orientation NaN.
  const double yaw = std::fmod(cols.mount_yaw_deg, 360.0) * std::numbers::pi / 180.0;
  const Eigen::Quaterniond mount(Eigen::AngleAxisd(yaw, Vec3::UnitZ()));

  Walk walk;
  walk.name = !options.name.empty() ? options.name : std::filesystem::path(source).stem().string();
  walk.sensor_id = options.sensor_id;
  walk.samples.reserve(table.rows.size());
  walk.poses.reserve(table.rows.size());
  for (const CsvRow& row : table.rows) {
    const auto num = [&](std::size_t c) {
      const double v = table.number(row, c);
      if (!std::isfinite(v))
        bad(table.where(row) + ": column '" + table.header[c] + "': '" + row.fields[c] + "' is not a finite number");
      return v;
    };
    const auto vec = [&](const std::vector<std::size_t>& c) { return Vec3(num(c[0]), num(c[1]), num(c[2])); };
    RawSample s;
    s.t = num(ct);
    if (!walk.samples.empty() && s.t < walk.samples.back().t) {
      bad(table.where(row) + ": time goes backwards (" + row.fields[ct] + " s after " +
          fmt(walk.samples.back().t, 3) + " s); rows must be in time order");
    }
    s.mag = Vec3(num(cmx), num(cmy), num(cmz));
    if (s.mag.norm() > options.max_field_ut) {
      bad(table.where(row) + ": field magnitude " + fmt(s.mag.norm(), 1) + " uT is implausible (limit " +
          fmt(options.max_field_ut, 0) + " uT); is the file in nanotesla or gauss instead of microtesla?");
    }
    if (!ca.empty()) s.accel = vec(ca);
    if (!cg.empty()) s.gyro = vec(cg);
    if (!cq.empty()) {
      const Eigen::Quaterniond q = with_finite_norm(Eigen::Quaterniond(num(cq[0]), num(cq[1]), num(cq[2]), num(cq[3])));
      if (q.norm() < 1e-6) bad(table.where(row) + ": quaternion has zero length");
      s.orientation = (q.normalized() * mount).normalized();
    }
    walk.poses.push_back(Point2{num(cx), num(cy)});
    if (croom) walk.rooms.push_back(row.fields[*croom]);
    walk.samples.push_back(std::move(s));
  }
  return walk;
}

Walk read_walk_csv(const std::filesystem::path& path, const WalkCsvOptions& options) {
  WalkCsvOptions o = options;
  if (o.name.empty()) o.name = path.stem().string();
  return parse_walk_csv(read_text_file(path), display_path(path), o);
}

}  // namespace lodestone
