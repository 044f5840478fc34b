// Writing and reading the Lodestone fingerprint CSV (format documented in fingerprint_csv.h).
// Reading is lenient about optional columns so hand-made or spreadsheet-edited files import.
#include "io/fingerprint_csv.h"

#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <ostream>

#include "io/csv_reader.h"
#include "io/csv_writer.h"
#include "io/file_access.h"
#include "io/io_error.h"

namespace lodestone {

namespace {

constexpr std::array<std::string_view, kComponentCount> kColumns = {"X_uT", "Y_uT", "Z_uT", "F_uT",
                                                                    "Hp_uT", "V_uT", "H_uT"};

void write_header(std::ostream& out) { out << kFingerprintCsvHeader << '\n'; }

void write_rows(std::ostream& out, const std::string& site_name, const std::vector<Fingerprint>& fps) {
  std::vector<std::string> f;
  for (const Fingerprint& fp : fps) {
    f.clear();
    f.push_back(csv_field(site_name));
    f.push_back(csv_number(fp.position.x));
    f.push_back(csv_number(fp.position.y));
    f.push_back(csv_field(fp.room));
    f.push_back(std::to_string(fp.sample_count));
    for (double v : fp.mean) f.push_back(csv_number(v));
    for (double v : fp.stddev) f.push_back(csv_number(v));
    f.push_back(csv_number(fp.timestamp));
    f.push_back(csv_field(fp.sensor_id));
    f.push_back(csv_field(fp.note));
    write_csv_row(out, f);
  }
}

}  // namespace

std::string_view component_column(Component c) { return kColumns[static_cast<std::size_t>(c)]; }

void write_fingerprint_csv(std::ostream& out, const std::string& site_name, const std::vector<Fingerprint>& fps) {
  write_header(out);
  write_rows(out, site_name, fps);
}

void write_fingerprint_csv(std::ostream& out, const Project& project) {
  write_header(out);
  for (const SiteData& s : project.sites) write_rows(out, s.site.name, s.fingerprints);
}

void write_fingerprint_csv(const std::filesystem::path& path, const Project& project) {
  write_file_atomically(path, [&](std::ostream& out) { write_fingerprint_csv(out, project); });
}

std::vector<SiteFingerprints> parse_fingerprint_csv(std::string_view text, const std::string& source) {
  const CsvTable table = parse_csv(text, source);
  const auto required = [&](std::string_view name) {
    const std::optional<std::size_t> c = table.column(name);
    if (!c) {
      throw IoError(IoError::Kind::BadFormat, source + ": not a Lodestone fingerprint CSV (no '" + std::string(name) +
                                                  "' column; expected header " + std::string(kFingerprintCsvHeader) + ")");
    }
    return *c;
  };
  const std::size_t cx = required("x_m"), cy = required("y_m");
  const auto site_col = table.column("site"), room_col = table.column("room"), n_col = table.column("n"),
             time_col = table.column("timestamp"), sensor_col = table.column("sensor_id"),
             note_col = table.column("note");
  std::array<std::optional<std::size_t>, kComponentCount> mean_col, sd_col;
  for (int k = 0; k < kComponentCount; ++k) {
    const std::string name(kColumns[static_cast<std::size_t>(k)]);
    mean_col[static_cast<std::size_t>(k)] = table.column(name);
    sd_col[static_cast<std::size_t>(k)] = table.column("sd_" + name);
  }

  const double nan = std::numeric_limits<double>::quiet_NaN();
  const auto text_of = [](const CsvRow& row, const std::optional<std::size_t>& c) {
    return c ? row.fields[*c] : std::string();
  };
  const auto value_of = [&](const CsvRow& row, const std::optional<std::size_t>& c) {
    if (!c) return nan;
    const std::optional<double> v = table.optional_number(row, *c);
    return v ? *v : nan;  // empty field: component not available
  };

  std::vector<SiteFingerprints> groups;
  for (const CsvRow& row : table.rows) {
    Fingerprint fp;
    fp.position = Point2{table.number(row, cx), table.number(row, cy)};
    if (!std::isfinite(fp.position.x) || !std::isfinite(fp.position.y))
      throw IoError(IoError::Kind::BadFormat, table.where(row) + ": position is not a finite number");
    fp.room = text_of(row, room_col);
    if (n_col) {
      const std::optional<double> n = table.optional_number(row, *n_col);
      if (n) {
        if (!(*n >= 0) || *n != std::floor(*n) || *n > std::numeric_limits<int>::max())
          throw IoError(IoError::Kind::BadFormat, table.where(row) + ": column 'n' must be a whole number >= 0");
        fp.sample_count = static_cast<int>(*n);
      }
    }
    for (std::size_t k = 0; k < static_cast<std::size_t>(kComponentCount); ++k) {
      fp.mean[k] = value_of(row, mean_col[k]);
      fp.stddev[k] = value_of(row, sd_col[k]);
    }
    const double t = value_of(row, time_col);
    fp.timestamp = std::isnan(t) ? 0.0 : t;
    fp.sensor_id = text_of(row, sensor_col);
    fp.note = text_of(row, note_col);

    const std::string site = text_of(row, site_col);
    SiteFingerprints* group = nullptr;
    for (SiteFingerprints& g : groups)
      if (g.site == site) group = &g;
    if (!group) group = &groups.emplace_back(SiteFingerprints{site, {}});
    group->fingerprints.push_back(std::move(fp));
  }
  return groups;
}

std::vector<SiteFingerprints> read_fingerprint_csv(const std::filesystem::path& path) {
  return parse_fingerprint_csv(read_text_file(path), display_path(path));
}

}  // namespace lodestone
