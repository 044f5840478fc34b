// Generic walk CSV import (a sample stream with a position per sample), with a column map for
// files whose headers differ, e.g. the Kok-Solin magnetic-SLAM recordings.
//
// Standard header names (any order, extra columns ignored; delimiter , tab or ; detected):
//   required  t (s), x, y (site metres), mx, my, mz (uT, sensor frame)
//   optional  ax, ay, az (m/s^2)  gx, gy, gz (rad/s)  qw, qx, qy, qz (device->world, world z up)
//             room (text)
// Optional groups are all-or-nothing (ax without ay/az is an error).
//
// Bad input is rejected, not skipped: the whole import fails with IoError BadFormat naming the
// line and column, because silently dropping rows would shift ground truth against the samples.
// Rejected: a missing required column; an empty, non-numeric, NaN or infinite value; a field
// magnitude above max_field_ut (5000 uT: above any phone magnetometer's range; nanotesla files
// trip it); time going backwards; a zero-length quaternion.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "survey/walk.h"

namespace lodestone {

// Which header holds each quantity. Parsed from the CLI's --columns text
//   "t=t_s,mx=mx_uT,my=my_uT,mz=mz_uT,x=x_m,y=y_m,qw=qw,qx=qx,qy=qy,qz=qz"
// (keys: t x y mx my mz ax ay az gx gy gz qw qx qy qz room, plus mount_yaw_deg=<degrees>);
// keys not given keep their standard name.
struct WalkColumns {
  std::string t = "t", x = "x", y = "y";
  std::string mx = "mx", my = "my", mz = "mz";
  std::string ax = "ax", ay = "ay", az = "az";
  std::string gx = "gx", gy = "gy", gz = "gz";
  std::string qw = "qw", qx = "qx", qy = "qy", qz = "qz";
  std::string room = "room";
  // Rotation of the magnetometer axes about the device z axis relative to the frame the
  // quaternion describes: stored orientation = q * Rz(mount_yaw_deg). Magnetometer values are
  // kept as recorded (sensor frame).
  double mount_yaw_deg = 0.0;
};

// IoError BadFormat for an unknown key, a duplicate key, a missing '=' or an empty name.
WalkColumns parse_walk_columns(std::string_view spec);

// Kok & Solin (MFI 2024) CSV dumps, header t_s,tm_s,x_m,y_m,z_m,xs_m,ys_m,zs_m,qw,qx,qy,qz,mx_uT,my_uT,mz_uT:
// t=t_s, positions x_m/y_m (ARKit ground truth), quaternion qw..qz, magnetometer mx_uT..mz_uT and
// mount_yaw_deg = 90: the magnetometer frame is rotated 90 deg about z from the ARKit body frame
// (their prepareData.m). Checked on the data: with it, the world-vertical field is steady
// (eight.csv -41.7 +- 1.7 uT, library.csv -43.3 +- 2.2 uT); without it the spread is 11 uT.
inline constexpr std::string_view kKokSolinColumnSpec =
    "t=t_s,x=x_m,y=y_m,mx=mx_uT,my=my_uT,mz=mz_uT,qw=qw,qx=qx,qy=qy,qz=qz,mount_yaw_deg=90";
WalkColumns kok_solin_columns();
// True when the header has every Kok-Solin column (used for auto-detection).
bool is_kok_solin_header(const std::vector<std::string>& header);

struct WalkCsvOptions {
  std::optional<WalkColumns> columns;  // nullopt: Kok-Solin if its header is detected, else standard names
  double max_field_ut = 5000.0;
  std::string name;                    // walk name; default: the file name without extension
  std::string sensor_id;
};

Walk read_walk_csv(const std::filesystem::path& path, const WalkCsvOptions& options = {});
Walk parse_walk_csv(std::string_view text, const std::string& source, const WalkCsvOptions& options = {});

}  // namespace lodestone
