// Indoor Location Competition 2.0 path-file parser and floor-folder import (formats described in
// /work/shared/datasets/ilc20-site2-F8/README.md and the competition repository).
#include "io/ilc_import.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

#include "io/csv_reader.h"
#include "io/file_access.h"
#include "io/io_error.h"
#include "io/json_reader.h"
#include "io/png_info.h"
#include "io/quaternion_range.h"

namespace lodestone {

namespace fs = std::filesystem;

namespace {

std::vector<std::string_view> split_tabs(std::string_view line) {
  std::vector<std::string_view> out;
  for (;;) {
    const std::size_t tab = line.find('\t');
    out.push_back(line.substr(0, tab));
    if (tab == std::string_view::npos) return out;
    line.remove_prefix(tab + 1);
  }
}

struct TimedVec {
  double t;
  Vec3 v;
};

// Index of the reading nearest to t in a time-sorted stream, if within the attach window.
std::optional<std::size_t> nearest(const std::vector<TimedVec>& stream, double t) {
  if (stream.empty()) return std::nullopt;
  const auto it = std::lower_bound(stream.begin(), stream.end(), t, [](const TimedVec& r, double x) { return r.t < x; });
  std::size_t best = static_cast<std::size_t>(it - stream.begin());
  if (best == stream.size() || (best > 0 && t - stream[best - 1].t <= stream[best].t - t)) {
    best = best == 0 ? 0 : best - 1;
  }
  if (std::fabs(stream[best].t - t) > kIlcAttachWindowS) return std::nullopt;
  return best;
}

void read_header_line(std::string_view line, IlcPathInfo& info) {
  for (std::string_view item : split_tabs(line.substr(1))) {
    const std::size_t colon = item.find(':');
    if (colon == std::string_view::npos) continue;
    const std::string_view key = item.substr(0, colon);
    const std::string value(item.substr(colon + 1));
    if (key == "SiteID") info.site_id = value;
    else if (key == "SiteName") info.site_name = value;
    else if (key == "FloorId") info.floor_id = value;
    else if (key == "FloorName") info.floor_name = value;
    else if (key == "Brand") info.brand = value;
    else if (key == "Model") info.model = value;
  }
}

}  // namespace

Walk parse_ilc_path(std::string_view text, const std::string& source, const std::string& name, IlcPathInfo* info_out) {
  IlcPathInfo info;
  Walk walk;
  walk.name = name;
  std::vector<TimedVec> accel, gyro, rotvec;

  std::size_t line_no = 0;
  while (!text.empty()) {
    const std::size_t nl = text.find('\n');
    std::string_view line = text.substr(0, nl);
    text = nl == std::string_view::npos ? std::string_view() : text.substr(nl + 1);
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (line.empty()) continue;
    if (line.front() == '#') {
      read_header_line(line, info);
      continue;
    }
    const std::vector<std::string_view> f = split_tabs(line);
    const auto where = [&] { return source + ":" + std::to_string(line_no); };
    if (f.size() < 2) throw IoError(IoError::Kind::BadFormat, where() + ": expected timestamp<TAB>TYPE<TAB>values");
    const std::string_view type = f[1];
    const bool used = type == "TYPE_WAYPOINT" || type == "TYPE_MAGNETIC_FIELD" || type == "TYPE_ACCELEROMETER" ||
                      type == "TYPE_GYROSCOPE" || type == "TYPE_ROTATION_VECTOR";
    if (!used) {
      ++info.ignored[std::string(type)];
      continue;  // Wi-Fi, beacons, uncalibrated streams...: formats vary, so they are not parsed
    }
    const std::size_t needed = type == "TYPE_WAYPOINT" ? 2 : 3;
    if (f.size() < 2 + needed) {
      throw IoError(IoError::Kind::BadFormat, where() + ": " + std::string(type) + " needs " +
                                                  std::to_string(needed) + " values");
    }
    const auto num = [&](std::size_t i, const char* what) {
      const std::optional<double> v = parse_number(f[i]);
      if (!v || !std::isfinite(*v)) {
        throw IoError(IoError::Kind::BadFormat, where() + ": " + what + " '" + std::string(f[i]) + "' is not a number");
      }
      return *v;
    };
    const double t = num(0, "timestamp") / 1000.0;  // ms -> s
    if (type == "TYPE_WAYPOINT") {
      walk.waypoints.push_back(Waypoint{t, Point2{num(2, "x"), num(3, "y")}});
      ++info.waypoints;
      continue;
    }
    const Vec3 v(num(2, "X"), num(3, "Y"), num(4, "Z"));
    if (type == "TYPE_MAGNETIC_FIELD") {
      RawSample s;
      s.t = t;
      s.mag = v;
      walk.samples.push_back(std::move(s));
      ++info.magnetic;
    } else if (type == "TYPE_ACCELEROMETER") {
      accel.push_back({t, v});
      ++info.accelerometer;
    } else if (type == "TYPE_GYROSCOPE") {
      gyro.push_back({t, v});
      ++info.gyroscope;
    } else {
      rotvec.push_back({t, v});
      ++info.rotation_vector;
    }
  }

  // Files are mostly in time order but not strictly (a waypoint may be logged late): sort, stably.
  const auto by_time = [](const auto& a, const auto& b) { return a.t < b.t; };
  std::stable_sort(walk.waypoints.begin(), walk.waypoints.end(), by_time);
  std::stable_sort(walk.samples.begin(), walk.samples.end(), by_time);
  std::stable_sort(accel.begin(), accel.end(), by_time);
  std::stable_sort(gyro.begin(), gyro.end(), by_time);
  std::stable_sort(rotvec.begin(), rotvec.end(), by_time);
  for (RawSample& s : walk.samples) {
    if (const auto i = nearest(accel, s.t)) s.accel = accel[*i].v;
    if (const auto i = nearest(gyro, s.t)) s.gyro = gyro[*i].v;
    if (const auto i = nearest(rotvec, s.t)) {
      const Vec3& r = rotvec[*i].v;
      const double w = std::sqrt(std::max(0.0, 1.0 - r.squaredNorm()));
      s.orientation = with_finite_norm(Eigen::Quaterniond(w, r.x(), r.y(), r.z())).normalized();
    }
  }
  walk.sensor_id = info.brand + (info.brand.empty() || info.model.empty() ? "" : " ") + info.model;
  if (info_out) *info_out = std::move(info);
  return walk;
}

Walk read_ilc_path(const fs::path& file, IlcPathInfo* info) {
  return parse_ilc_path(read_text_file(file), display_path(file), file.stem().string(), info);
}

namespace {

// The steps of a floor import, shared by the file and the in-memory entry points so both check
// the same things in the same order.
struct FloorSize {
  double width_m = 0, height_m = 0;
};

// floor_info.json: {"map_info": {"height": <m>, "width": <m>}}
FloorSize floor_size(std::string_view json_text, const std::string& source) {
  const JsonValue info = parse_json(json_text, source);
  const JsonValue* map_info = info.find("map_info");
  const auto dimension = [&](const char* key) {
    const JsonValue* v = map_info ? map_info->find(key) : nullptr;
    const std::optional<double> d = v ? v->number() : std::nullopt;
    if (!d || !(*d > 0) || !std::isfinite(*d)) {
      throw IoError(IoError::Kind::BadFormat, source + ": map_info." + key + " must be a positive number of metres");
    }
    return *d;
  };
  const double width_m = dimension("width");
  return FloorSize{width_m, dimension("height")};
}

void set_plan(Site& site, std::vector<std::uint8_t> png, const std::string& source, const FloorSize& floor) {
  site.plan.image = std::move(png);
  const std::optional<ImageSize> size = png_size(site.plan.image);
  if (!size) throw IoError(IoError::Kind::BadFormat, source + ": is not a PNG image");
  site.plan.image_path = source;
  site.plan.width_px = size->width;
  site.plan.height_px = size->height;
  site.plan.metres_per_pixel = 0.5 * (floor.width_m / size->width + floor.height_m / size->height);
  site.plan.origin_u_px = 0.0;
  site.plan.origin_v_px = size->height;
}

void add_path(SiteData& data, std::string_view text, const std::string& source, const std::string& name) {
  IlcPathInfo path_info;
  data.walks.push_back(parse_ilc_path(text, source, name, &path_info));
  if (data.site.name.empty() && !path_info.site_name.empty()) {
    data.site.name = path_info.site_name + (path_info.floor_name.empty() ? "" : " " + path_info.floor_name);
  }
}

}  // namespace

SiteData import_ilc_floor(const fs::path& folder) {
  std::error_code ec;
  if (!fs::is_directory(folder, ec)) throw IoError(IoError::Kind::NotFound, display_path(folder) + ": no such folder");

  const fs::path info_path = folder / "floor_info.json";
  const FloorSize floor = floor_size(read_text_file(info_path), display_path(info_path));

  SiteData data;
  const fs::path image_path = folder / "floor_image.png";
  if (fs::exists(image_path, ec)) set_plan(data.site, read_binary_file(image_path), display_path(image_path), floor);

  const fs::path paths_dir = folder / "path_data_files";
  if (!fs::is_directory(paths_dir, ec))
    throw IoError(IoError::Kind::NotFound, display_path(paths_dir) + ": no such folder (expected the path files)");
  std::vector<fs::path> files;
  for (const fs::directory_entry& e : fs::directory_iterator(paths_dir, ec))
    if (e.is_regular_file() && e.path().extension() == ".txt") files.push_back(e.path());
  if (ec) throw IoError(IoError::Kind::NotFound, display_path(paths_dir) + ": cannot be listed (" + ec.message() + ")");
  std::sort(files.begin(), files.end());

  for (const fs::path& f : files) add_path(data, read_text_file(f), display_path(f), f.stem().string());
  if (data.site.name.empty()) {
    const fs::path clean = folder.filename().empty() ? folder.parent_path() : folder;  // "F8/" -> "F8"
    data.site.name = clean.filename().string();
  }
  return data;
}

SiteData parse_ilc_floor(std::string_view floor_info_json, const std::optional<std::vector<std::uint8_t>>& floor_image,
                         const std::vector<IlcPathText>& path_files, const std::string& folder_name) {
  const FloorSize floor = floor_size(floor_info_json, folder_name + "/floor_info.json");
  SiteData data;
  if (floor_image) set_plan(data.site, *floor_image, folder_name + "/floor_image.png", floor);
  for (const IlcPathText& f : path_files)
    add_path(data, f.text, folder_name + "/path_data_files/" + f.name + ".txt", f.name);
  if (data.site.name.empty()) data.site.name = folder_name;
  return data;
}

}  // namespace lodestone
