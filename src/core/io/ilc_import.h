// Import of Indoor Location Competition 2.0 data (Microsoft Research / XYZ10): path files as walks
// with waypoint ground truth, and a whole floor folder as a site with its embedded plan.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "survey/project.h"

namespace lodestone {

// What a path file held, for reports ("ignored 1,204 TYPE_WIFI lines").
struct IlcPathInfo {
  std::string site_id, site_name, floor_id, floor_name, brand, model;
  std::size_t waypoints = 0, magnetic = 0, accelerometer = 0, gyroscope = 0, rotation_vector = 0;
  std::map<std::string, std::size_t> ignored;  // other TYPE_... lines, by type
};

// Samples get the accelerometer, gyroscope and rotation-vector reading nearest in time, when one
// lies within this window (the streams are interleaved at the same 50 Hz rate in practice).
inline constexpr double kIlcAttachWindowS = 0.1;

// Reads one path file: '#' metadata lines; data lines "timestamp_ms<TAB>TYPE_...<TAB>values".
// Times become Unix seconds (ms / 1000). TYPE_WAYPOINT -> waypoints (x, y metres, sorted by
// time), TYPE_MAGNETIC_FIELD -> samples (uT; the accuracy column is dropped); TYPE_ACCELEROMETER,
// TYPE_GYROSCOPE and TYPE_ROTATION_VECTOR (device->ENU, w = sqrt(max(0, 1-x²-y²-z²))) are attached
// to the nearest sample; every other type is counted and ignored. Walk name = file stem, sensor id
// = "Brand Model". IoError BadFormat (with line number) for a malformed line of a used type.
Walk read_ilc_path(const std::filesystem::path& file, IlcPathInfo* info = nullptr);
Walk parse_ilc_path(std::string_view text, const std::string& source, const std::string& name,
                    IlcPathInfo* info = nullptr);

// Reads a floor folder (floor_info.json, floor_image.png, path_data_files/*.txt in name order):
// site name "<SiteName> <FloorName>" from the first path file's header (else the folder name),
// the PNG embedded as the plan, every path file as a walk. Plan scale: the competition frame has
// its origin at the image's bottom-left, y up, and the image spans width x height metres. The x
// and y scales differ slightly (site2/F8: 236.71 m / 800 px = 0.29589 vs 219.75 m / 742 px =
// 0.29616 m/px); FloorPlan has one scale, so the mean is used, which bounds the plan-overlay error
// at about 0.1 m on either axis. origin_u_px = 0, origin_v_px = height_px.
// Without floor_image.png the site has no plan (metres_per_pixel 0); walks are still imported.
SiteData import_ilc_floor(const std::filesystem::path& folder);

// The same import from contents already in memory (the fuzzer and tests): floor_info.json's text,
// floor_image.png's bytes (nullopt: no image), the path files in name order, and the folder name
// that names the site when no path file does. Checks and errors as import_ilc_floor, in its order.
struct IlcPathText {
  std::string name;  // file stem: the walk name
  std::string text;
};
SiteData parse_ilc_floor(std::string_view floor_info_json, const std::optional<std::vector<std::uint8_t>>& floor_image,
                         const std::vector<IlcPathText>& path_files, const std::string& folder_name);

}  // namespace lodestone
