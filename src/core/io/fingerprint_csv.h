// The Lodestone fingerprint CSV: one row per fingerprint, comma-separated, UTF-8, header
//   site,x_m,y_m,room,n,X_uT,Y_uT,Z_uT,F_uT,Hp_uT,V_uT,H_uT,
//   sd_X_uT,sd_Y_uT,sd_Z_uT,sd_F_uT,sd_Hp_uT,sd_V_uT,sd_H_uT,timestamp,sensor_id,note
// (one line in the file). Columns:
//   site       site name                       x_m, y_m   position in site metres (x right, y up)
//   room       room name, may be empty          n          samples the mean was taken over
//   X_uT Y_uT Z_uT  mean sensor-frame X', Y', Z'    F_uT  mean |B|    Hp_uT  mean H' = hypot(X', Y')
//   V_uT       mean tilt-compensated vertical Z (positive down)      H_uT  mean tilt-compensated H
//   sd_*       population standard deviation of the same component
//   timestamp  capture time, Unix seconds       sensor_id, note   free text
// All values in microtesla. A component that could not be computed (no gravity: V, H) is an
// empty field. Numbers are written in shortest round-trip form, so write -> read is exact.
// Raw samples and project-file ids are not part of this format.
#pragma once

#include <filesystem>
#include <iosfwd>
#include <string>
#include <string_view>
#include <vector>

#include "fingerprint/fingerprint.h"
#include "survey/project.h"

namespace lodestone {

inline constexpr std::string_view kFingerprintCsvHeader =
    "site,x_m,y_m,room,n,X_uT,Y_uT,Z_uT,F_uT,Hp_uT,V_uT,H_uT,"
    "sd_X_uT,sd_Y_uT,sd_Z_uT,sd_F_uT,sd_Hp_uT,sd_V_uT,sd_H_uT,timestamp,sensor_id,note";

// Column name of a component's mean ("X_uT", ..., "H_uT"); the std column is "sd_" + that.
// Also used by the JSON and GeoJSON exports so all three name values alike.
std::string_view component_column(Component c);

struct SiteFingerprints {
  std::string site;
  std::vector<Fingerprint> fingerprints;
};

// Header line plus one row per fingerprint.
void write_fingerprint_csv(std::ostream& out, const std::string& site_name, const std::vector<Fingerprint>& fps);
// Every site of the project, in order, under one header.
void write_fingerprint_csv(std::ostream& out, const Project& project);
void write_fingerprint_csv(const std::filesystem::path& path, const Project& project);  // temp file + rename

// Reads rows grouped by site (groups in order of first appearance, rows in file order).
// Required columns: x_m, y_m; every other column of the header is optional (missing means empty/NaN/0)
// and unknown columns are ignored; the delimiter may also be tab or semicolon.
// IoError BadFormat with the line number for non-numeric values, a non-finite position, or a
// negative / non-integer n.
std::vector<SiteFingerprints> parse_fingerprint_csv(std::string_view text, const std::string& source);
std::vector<SiteFingerprints> read_fingerprint_csv(const std::filesystem::path& path);

}  // namespace lodestone
