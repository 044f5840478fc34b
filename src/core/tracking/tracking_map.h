// A field map as the particle filter reads it: a regular grid over the walkable area holding, per
// cell and per component, the map's predicted mean and the sd of a new reading there. Looking a
// particle up is one index computation, so a filter step over thousands of particles never
// evaluates the GP itself. A particle that leaves the walkable area (the rooms minus the
// obstacles; on a site without rooms, the database's bounding box with a margin, minus the
// obstacles) dies; a walkable cell away from the database has no value (the map knows nothing
// there), so a reading neither favours nor kills a particle in it.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "field/field_components.h"
#include "fingerprint/fingerprint.h"
#include "survey/geometry.h"
#include "survey/site.h"
#include "survey/walk.h"

namespace lodestone {

enum class TrackMapKind { Gp, Cells, Idw };
std::string_view track_map_key(TrackMapKind k);  // "gp", "cells", "idw"
std::optional<TrackMapKind> track_map_from_key(std::string_view key);

struct TrackingLayer {
  Component component = Component::F;
  std::vector<float> mean_ut;  // one per grid cell; NaN where the map has no value
  std::vector<float> sd_ut;    // sd of a new reading (field, sensor noise, position error)
  float value_range_ut = 1.0f; // spread of plausible readings, for the robust likelihood's floor
};

class TrackingMap {
 public:
  TrackingMap() = default;
  // An empty grid covering `bounds` at `resolution_m` (coarsened until it has at most max_cells);
  // `walkable` decides each cell from its centre. Throws std::invalid_argument for empty bounds or
  // a resolution that is not positive.
  TrackingMap(const Bounds& bounds, double resolution_m, const std::function<bool(const Point2&)>& walkable,
              std::size_t max_cells = 4'000'000);

  // Fills a layer from the map's predictions at the walkable cell centres (in walkable_cells()
  // order); a NaN mean leaves the cell unmapped (still walkable).
  void add_layer(Component c, const std::function<void(const std::vector<Point2>&, std::vector<float>& mean,
                                                       std::vector<float>& sd)>& predict);

  // Index of the walkable cell containing (x, y), or -1.
  int cell(double x, double y) const {
    const double fx = (x - x0_) * inv_res_, fy = (y - y0_) * inv_res_;
    if (!(fx >= 0.0 && fy >= 0.0 && fx < nx_ && fy < ny_)) return -1;  // also false for NaN
    const int i = static_cast<int>(fy) * nx_ + static_cast<int>(fx);
    return walkable_[static_cast<std::size_t>(i)] ? i : -1;
  }
  bool walkable(double x, double y) const { return cell(x, y) >= 0; }
  Point2 centre(int cell) const;
  const std::vector<int>& walkable_cells() const { return walkable_list_; }
  // Walkable cells where every layer has a value: where a device can be found from its readings.
  const std::vector<int>& mapped_cells() const { return mapped_list_; }
  const std::vector<TrackingLayer>& layers() const { return layers_; }
  double resolution_m() const { return res_; }
  int nx() const { return nx_; }
  int ny() const { return ny_; }
  double walkable_area_m2() const { return static_cast<double>(walkable_list_.size()) * res_ * res_; }

  // Distance over which the map's field decorrelates (GP length-scale, cell size): the filter
  // weighs a reading once per this much travel, so correlated readings are not counted twice.
  double correlation_length_m = 1.0;
  std::string description;  // for reports: "Gaussian process (SE, l = 0.42 m)", "cells of 1 m", ...

 private:
  void rebuild_walkable_list();
  double x0_ = 0, y0_ = 0, res_ = 1, inv_res_ = 1;
  int nx_ = 0, ny_ = 0;
  std::vector<std::uint8_t> walkable_;
  std::vector<int> walkable_list_, mapped_list_;
  std::vector<TrackingLayer> layers_;
};

// What a tracking map is built from: the database (a site's fingerprints, and/or walks with ground
// truth) and the site whose rooms and obstacles bound the walkable area.
struct TrackMapInput {
  Site site;
  std::vector<Fingerprint> fingerprints;
  std::vector<Walk> walks;
  // On a site without rooms, how far beyond the database's bounding box a device may walk (the
  // unsurveyed rest of a floor): a building-scale margin, not a property of one recording.
  double margin_m = 5.0;
  // How far from a database position the GP map is used (at least its length-scale); beyond, the
  // map is taken to know nothing.
  double mapped_reach_m = 1.0;
  double cell_m = 0.5;    // cell size when cells are binned from walks (kind Cells, Idw)
};

// The tracking map of `kind` for each component. For Gp the component's GP is fitted (readings of
// the walks when there are any, else the fingerprints); when it cannot be fitted the cell map is
// used instead and *fallback says why. Throws std::invalid_argument when the database has nothing
// to map for a component.
TrackingMap build_tracking_map(const TrackMapInput& in, TrackMapKind kind, const std::vector<Component>& components,
                               std::string* fallback = nullptr);

}  // namespace lodestone
