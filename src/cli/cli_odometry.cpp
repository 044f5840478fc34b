// Choosing and computing a walk's odometry for the motion verbs.
#include "cli_odometry.h"

#include <stdexcept>
#include <vector>

#include "io/csv_reader.h"

namespace lodestone::cli {

namespace {
bool is_csv(const std::string& path) { return path.size() >= 4 && path.substr(path.size() - 4) == ".csv"; }
}  // namespace

std::size_t trim_to_truth(Walk& w) {
  std::size_t first = 0, last = w.samples.size();
  while (first < w.samples.size() && !w.position_of_sample(first)) ++first;
  while (last > first && !w.position_of_sample(last - 1)) --last;
  if (first == last) throw std::invalid_argument("truth-noise odometry: '" + w.name + "' has no ground truth");
  for (std::size_t i = first; i < last; ++i)
    if (!w.position_of_sample(i)) throw std::invalid_argument("truth-noise odometry: '" + w.name + "' has a gap in its ground truth");
  const std::size_t dropped = w.samples.size() - (last - first);
  if (dropped == 0) return 0;
  std::vector<RawSample> kept(w.samples.begin() + static_cast<std::ptrdiff_t>(first),
                              w.samples.begin() + static_cast<std::ptrdiff_t>(last));
  if (w.poses.size() == w.samples.size())
    w.poses = std::vector<Point2>(w.poses.begin() + static_cast<std::ptrdiff_t>(first),
                                  w.poses.begin() + static_cast<std::ptrdiff_t>(last));
  if (w.rooms.size() == w.samples.size())
    w.rooms = std::vector<std::string>(w.rooms.begin() + static_cast<std::ptrdiff_t>(first),
                                       w.rooms.begin() + static_cast<std::ptrdiff_t>(last));
  w.samples = std::move(kept);
  return dropped;
}

bool has_velocity_columns(const std::string& path) {
  const CsvTable t = read_csv(path);
  return t.has_column("v") && t.has_column("w");
}

OdometrySource default_odometry_source(const std::string& path, OdometrySource fallback) {
  return is_csv(path) && has_velocity_columns(path) ? OdometrySource::Columns : fallback;
}

Odometry walk_odometry(const std::string& path, Walk& walk, OdometrySource source, const OdometryParams& params) {
  switch (source) {
    case OdometrySource::TruthNoise: {
      const std::size_t dropped = trim_to_truth(walk);
      Odometry o = truth_noise_odometry(walk, params);
      if (dropped) o.note += "; " + std::to_string(dropped) + " samples outside the ground-truth span dropped";
      return o;
    }
    case OdometrySource::Pdr: return pdr_odometry(walk, params);
    case OdometrySource::Columns:
      if (!is_csv(path)) throw std::invalid_argument("--odometry columns reads v, w from a walk CSV");
      return column_odometry(path, walk);
  }
  throw std::invalid_argument("unknown odometry source");
}

}  // namespace lodestone::cli
